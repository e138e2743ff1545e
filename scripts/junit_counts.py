"""Read pytest's JUnit XML files: the counts of a CI leg, or the total over legs.

python3 scripts/junit_counts.py FILE...        -> "N passed, N failed, N skipped" (summed)
python3 scripts/junit_counts.py --ran FILE     -> exit 1 when FILE ran no test
python3 scripts/junit_counts.py --total FILE.. -> "total: N passed, N failed, N skipped"
"""

import os
import sys
from typing import Dict, List
import xml.etree.ElementTree as ElementTree


def counts(path: str) -> Dict[str, int]:
    """Return the tests, failed (failures and errors) and skipped counts of one file."""
    root = ElementTree.parse(path).getroot()
    suites = [root] if root.tag == 'testsuite' else root.findall('testsuite')
    total = {'tests': 0, 'failed': 0, 'skipped': 0}
    for suite in suites:
        total['tests'] += int(suite.get('tests', 0))
        total['failed'] += int(suite.get('failures', 0)) + int(suite.get('errors', 0))
        total['skipped'] += int(suite.get('skipped', 0))
    return total


def summed(paths: List[str]) -> Dict[str, int]:
    """Return the counts of several files added up."""
    total = {'tests': 0, 'failed': 0, 'skipped': 0}
    for path in paths:
        for key, value in counts(path).items():
            total[key] += value
    return total


def line(c: Dict[str, int]) -> str:
    """Return the plain closing line of counts."""
    passed = c['tests'] - c['failed'] - c['skipped']
    return f'{passed} passed, {c["failed"]} failed, {c["skipped"]} skipped'


def main(argv: List[str]) -> int:
    """Print counts (or check that tests ran); see the module docstring."""
    if argv[:1] == ['--ran']:
        c = counts(argv[1])
        return 0 if c['tests'] - c['skipped'] > 0 else 1
    if argv[:1] == ['--total']:
        print(f'total: {line(summed([p for p in argv[1:] if os.path.exists(p)]))}')
        return 0
    print(line(summed(argv)))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
