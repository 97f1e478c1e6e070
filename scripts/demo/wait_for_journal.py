#!/usr/bin/python3
"""Wait until a wm_json_bridge journal holds at least N documents (or time runs out).

usage: wait_for_journal.py JOURNAL N TIMEOUT_S     exit 0 when N documents are there, 1 on timeout
"""
import json
import os
import sys
import time


def documents(path):
    if not os.path.exists(path):
        return []
    docs = []
    with open(path, encoding="utf-8") as stream:
        for line in stream:
            try:
                docs.append(json.loads(line))
            except json.JSONDecodeError:
                break  # a line still being written
    return docs


def main(path, wanted, timeout_s):
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        if len(documents(path)) >= wanted:
            return 0
        time.sleep(0.2)
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], int(sys.argv[2]), float(sys.argv[3])))
