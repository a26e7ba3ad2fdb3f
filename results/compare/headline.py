#!/usr/bin/env python3
"""Formats limbic compare's compare.json as results/compare/README.md: the headline table of
the seed's Table 6.2 (BEL vs RRT), every planner's medians, and the SPEC section 11 ratios."""
import json
import math
import sys


def cell(case, metric, digits):
    value = case[metric]["median"] if case else None
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    return "%.*f" % (digits, value)


def success(case):
    return "%d/%d" % (case["successes"], case["runs"]) if case else "-"


def ratio(a, b):
    if a is None or b is None or a == 0 or b == 0:
        return "-"
    return "%.2f" % (a / b)


def median(case, metric):
    if not case or case["successes"] == 0:
        return None
    return case[metric]["median"]


def main():
    data = json.load(open(sys.argv[1]))
    config = data["config"]
    cases = {}
    queries = []
    for c in data["cases"]:
        key = (c["world"], c["query"])
        if key not in queries:
            queries.append(key)
        cases[key + (c["planner"],)] = c
    planners = config["planners"]
    print("# Planner comparison (seed Table 6.2, measured)\n")
    print("Regenerate from the repository root with `results/compare/regenerate.sh "
          "[path/to/limbic]`.\n")
    limits = ", ".join("%s %g s" % kv for kv in config["planner_time_limits_s"].items())
    print("%d seeded runs per planner and query (seeds %d..%d), time limit %g s per run%s, "
          "%d jobs; wall time %.0f s on %s (%s). Medians over runs; path metrics over successful "
          "runs only. Asymptotically optimal planners (rrtstar, prmstar) run to their limit.\n"
          % (config["runs"], config["seed"], config["seed"] + config["runs"] - 1,
             config["time_limit_s"], " (" + limits + ")" if limits else "", config["jobs"],
             data["wall_time_s"], data["machine"]["host"], data["machine"]["cpu"]))
    if "bel" in planners and "rrt" in planners:
        print("## BEL vs RRT\n")
        print("| world/query | success BEL | success RRT | time BEL [s] | time RRT [s] "
              "| length BEL [m] | length RRT [m] | clearance BEL [m] | clearance RRT [m] |")
        print("|---|---|---|---|---|---|---|---|---|")
        for w, q in queries:
            b, r = cases.get((w, q, "bel")), cases.get((w, q, "rrt"))
            print("| %s/%s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                w, q, success(b), success(r), cell(b, "planning_time_s", 4),
                cell(r, "planning_time_s", 4), cell(b, "path_length_m", 2),
                cell(r, "path_length_m", 2), cell(b, "min_clearance_m", 3),
                cell(r, "min_clearance_m", 3)))
        print()
    if all(p in planners for p in ("bel", "rrtconnect", "rrtstar")):
        print("## SPEC section 11 ratios\n")
        print("| world/query | BEL time / RRTConnect time | BEL length / RRT* length |")
        print("|---|---|---|")
        for w, q in queries:
            b = cases.get((w, q, "bel"))
            print("| %s/%s | %s | %s |" % (
                w, q, ratio(median(b, "planning_time_s"),
                            median(cases.get((w, q, "rrtconnect")), "planning_time_s")),
                ratio(median(b, "path_length_m"),
                      median(cases.get((w, q, "rrtstar")), "path_length_m"))))
        print()
    print("## Every planner: success, median time [s], median length [m]\n")
    print("| world/query | " + " | ".join(planners) + " |")
    print("|---|" + "---|" * len(planners))
    for w, q in queries:
        row = []
        for p in planners:
            c = cases.get((w, q, p))
            row.append("%s, %s, %s" % (success(c), cell(c, "planning_time_s", 3),
                                       cell(c, "path_length_m", 1)))
        print("| %s/%s | %s |" % (w, q, " | ".join(row)))
    print("\nFiles: `compare.csv`/`compare.json` (per case: success rate, q1/median/q3 of time, "
          "length, clearance, turning angle, collision checks), `runs.csv` (every run), "
          "`*.log` (OMPL benchmark logs: `ompl_benchmark_statistics *.log -d db.sqlite`, then "
          "Planner Arena), `paths_*.png` (first successful path of each planner, top and side "
          "views), `box_*.png` (time and length per planner), `table.txt` (stdout).")


if __name__ == "__main__":
    main()
