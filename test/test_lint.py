"""Linters as tests: ruff the ament way (99 columns, single quotes, PEP 257) and package.xml."""

import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest
from rosenv import REPO

PACKAGE_XMLS = ['package.xml', os.path.join('msg_defs', 'package.xml'),
                os.path.join('tf2_defs', 'package.xml')]


def test_ruff_is_clean():
    ruff = os.path.join(os.path.dirname(sys.executable), 'ruff')
    out = subprocess.run([ruff, 'check', '--no-cache', '.'], cwd=REPO, capture_output=True,
                         text=True, timeout=300)
    assert out.returncode == 0, out.stdout[-5000:] + out.stderr[-2000:]


def test_flake8_ament_style_on_nodes():
    """Run flake8 as ament_flake8 would (99 columns, single quotes) on the ROS-facing code."""
    paths = [p for p in ('planner_pkg/nodes', 'launch', 'setup.py') if
             os.path.exists(os.path.join(REPO, p))]
    out = subprocess.run(
        [sys.executable, '-m', 'flake8', '--max-line-length=99', '--inline-quotes=single',
         '--extend-ignore=D100,D104,D107,D203,D212,D213,D404,W503,D401', *paths],
        cwd=REPO, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout[-5000:] + out.stderr[-2000:]


@pytest.mark.parametrize('relpath', PACKAGE_XMLS)
def test_package_xml_is_valid(relpath):
    from catkin_pkg.package import parse_package

    path = os.path.join(REPO, relpath)
    root = ET.parse(path).getroot()  # well-formed XML
    assert root.tag == 'package' and root.get('format') == '3'
    package = parse_package(path)  # catkin_pkg validation (names, e-mails, dependencies)
    package.validate()
    assert package.maintainers and all('@' in m.email for m in package.maintainers)
    assert package.get_build_type() in ('ament_python', 'ament_cmake')
