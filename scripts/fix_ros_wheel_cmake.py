"""Point the CMake exports of the ROS 2 PyPI wheels at this interpreter's headers.

The `ros-jazzy-*` wheels were built in a manylinux image and their exported CMake targets
(`*__rosidl_generator_pyExport.cmake`) name that image's Python and NumPy include directories,
which do not exist here. Building an interface package against them then fails with
"Imported target ... includes non-existent path". This rewrites those two paths in the prefix
of the running interpreter. Each file is replaced, never written in place: uv installs files as
hard links to its cache, which other venvs share. Idempotent: a second run changes nothing.
"""

import glob
import os
import sys
import sysconfig

import numpy

BUILD_IMAGE_PREFIXES = ('/opt/python/cp311-cp311', '/opt/python/cp310-cp310',
                        '/opt/python/cp312-cp312')


def main() -> int:
    """Rewrite the include paths; print how many files changed."""
    python_include = sysconfig.get_paths()['include']
    numpy_include = numpy.get_include()
    changed = 0
    pattern = os.path.join(sys.prefix, 'share', '*', 'cmake', '*Export.cmake')
    for path in glob.glob(pattern):
        with open(path, encoding='utf-8') as stream:
            text = stream.read()
        fixed = text
        for prefix in BUILD_IMAGE_PREFIXES:
            version = prefix.rsplit('cp', 1)[-1]
            py = f'python{version[0]}.{version[1:]}'
            fixed = fixed.replace(f'{prefix}/include/{py}', python_include)
            fixed = fixed.replace(f'{prefix}/lib/{py}/site-packages/numpy/_core/include',
                                  numpy_include)
        if fixed != text:
            fresh = path + '.fixed'
            with open(fresh, 'w', encoding='utf-8') as stream:
                stream.write(fixed)
            os.replace(fresh, path)
            changed += 1
    print(f'fix_ros_wheel_cmake: {changed} export file(s) rewritten')
    return 0


if __name__ == '__main__':
    sys.exit(main())
