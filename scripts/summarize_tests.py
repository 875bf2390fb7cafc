#!/usr/bin/env python3
"""Counts the test cases of every JUnit XML file under a directory and prints
'N passed, N failed', after the end of each failed test's message (so that the last lines of a
log say why). Exits 1 when a test failed or when there are no tests at all."""
import pathlib
import sys
import xml.etree.ElementTree as ET

MESSAGE_TAIL = 1500  # characters of a failure's message and text shown


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build/test_results")
    passed = failed = 0
    failures = []
    for path in sorted(root.rglob("*.xml")):
        try:
            tree = ET.parse(path)
        except ET.ParseError as error:
            failed += 1
            failures.append(f"{path}: unreadable result file ({error})")
            continue
        for case in tree.iter("testcase"):
            if case.get("status") == "notrun" or case.find("skipped") is not None:
                continue
            bad = case.find("failure") is not None or case.find("error") is not None
            name = f"{case.get('classname')}.{case.get('name')}"
            if bad:
                failed += 1
                failures.append(f"{path.name}: {name}")
                problem = case.find("failure") if case.find("failure") is not None else case.find("error")
                text = ((problem.get("message") or "") + "\n" + (problem.text or "")).strip()
                print(f"--- {path.name}: {name} failed; its message ends:\n{text[-MESSAGE_TAIL:]}\n")
            else:
                passed += 1
    for line in failures:
        print("FAILED " + line)
    print(f"{passed} passed, {failed} failed")
    sys.exit(1 if failed or passed == 0 else 0)


if __name__ == "__main__":
    main()
