#!/usr/bin/python3
"""Sum the JUnit XML results under a directory, counting test cases (not suite attributes).

catkin_test_results adds a gtest file's <testsuites> totals to its <testsuite> totals, which
doubles gtest counts, and counts each rostest's wrapper file as one more test. Here every
<testcase> counts once; a rostest wrapper (rostest-*.xml) counts only when it reports that its
test never produced results.
usage: test_totals.py RESULTS_DIR    prints per-file lines and "N passed, N failed, N skipped"
exit status: 0 all passed, 1 a failure or error, 2 no test found
"""
import os
import sys
import xml.etree.ElementTree as ElementTree


def count_cases(path):
    """(passed, failed, skipped) of one JUnit file; an unparsable file is one failure."""
    try:
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError:
        return 0, 1, 0
    passed = failed = skipped = 0
    for case in root.iter("testcase"):
        outcome = {child.tag for child in case}
        if outcome & {"failure", "error"}:
            failed += 1
        elif "skipped" in outcome or case.get("status") == "notrun":
            skipped += 1
        else:
            passed += 1
    return passed, failed, skipped


def main(results_dir):
    totals = [0, 0, 0]
    for directory, _, files in sorted(os.walk(results_dir)):
        for name in sorted(f for f in files if f.endswith(".xml")):
            path = os.path.join(directory, name)
            passed, failed, skipped = count_cases(path)
            if name.startswith("rostest-"):
                passed = 0  # the wrapper of a rosunit file counted on its own
            totals = [t + n for t, n in zip(totals, (passed, failed, skipped))]
            print(f"{os.path.relpath(path, results_dir)}: {passed} passed, {failed} failed, {skipped} skipped")
    print(f"{totals[0]} passed, {totals[1]} failed, {totals[2]} skipped")
    if totals[1]:
        return 1
    return 0 if totals[0] else 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
