#!/usr/bin/env python3
"""Formats the co-design summaries of results/codesign_worlds/<world>/summary.json as one
Markdown table (BEL planner online with BELBIC and with the fitted PID, per world)."""
import json
import os
import sys


def main(root):
    print("| world | controller | reached goal | collided | time to goal [s] | RMSE to path [m] "
          "| min clearance [m] | effort ∫ΣU² dt |")
    print("|---|---|---|---|---|---|---|---|")
    for world in sorted(os.listdir(root)):
        path = os.path.join(root, world, "summary.json")
        if not os.path.exists(path):
            continue
        for r in json.load(open(path)):
            time = "%.2f" % r["time_to_goal_s"] if r["time_to_goal_s"] is not None else "-"
            print("| %s | %s | %s | %s | %s | %.3f | %.3f | %.1f |" % (
                world, r["controller"].upper(), "yes" if r["success"] else "no",
                "yes" if r["collided"] else "no", time, r["rmse_to_path_m"],
                r["min_clearance_m"], r["control_effort"]))


if __name__ == "__main__":
    main(sys.argv[1])
