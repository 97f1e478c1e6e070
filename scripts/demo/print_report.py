#!/usr/bin/python3
"""Print a `detect --json` report as a table a person can read.

usage: print_report.py REPORT.json [TITLE]
"""
import json
import sys


def main(path, title):
    with open(path, encoding="utf-8") as stream:
        report = json.load(stream)
    timing_ms = 1000.0 * report["timing"]["median_total_s"]
    print(f"\n{title}: {report['counts']['exceeding']} exceeding, {report['counts']['missing']} missing "
          f"(mode {report['mode']}, {report['algorithm']}, cycle {timing_ms:.1f} ms)")
    print(f"  {'kind':9} {'centre x y z [m]':24} {'volume [m3]':>11} {'cells':>6}  region")
    for cluster in report["clusters"]:
        centre = " ".join(f"{c:6.2f}" for c in cluster["center"])
        region = cluster.get("region_id") or ""
        print(f"  {cluster['kind']:9} {centre:24} {cluster['volume']:11.4f} {cluster['cells']:6d}  {region}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else sys.argv[1])
