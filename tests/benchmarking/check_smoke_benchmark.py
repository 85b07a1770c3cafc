#!/usr/bin/env python3
"""End-to-end check of `kinonav bench` on benchmarks/smoke.yaml.

usage: check_smoke_benchmark.py KINONAV SMOKE_YAML WORK_DIR

Runs the benchmark whole and as two shards merged afterwards, opens the Planner Arena databases
with sqlite3 and checks that kinonav's custom run columns exist and hold sane values.
"""
import math
import os
import shutil
import sqlite3
import subprocess
import sys

CUSTOM = {"duration": "REAL", "effort": "REAL", "soft_cost": "REAL", "kinodynamic_cost": "REAL",
          "path_length": "REAL", "min_clearance": "REAL", "max_speed": "REAL", "max_acceleration": "REAL",
          "speed_violation": "REAL", "acceleration_violation": "REAL", "collision_free": "BOOLEAN",
          "within_limits": "BOOLEAN", "valid": "BOOLEAN"}
PLANNERS = {"kinodynamic_astar", "grid_astar", "sst", "rrtstar"}
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def run(args, expect=0):
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != expect:
        print(p.stdout, p.stderr)
        sys.exit("command %s exited %d, expected %d" % (" ".join(args), p.returncode, expect))
    return p


def rows(db, sql):
    con = sqlite3.connect(db)
    con.row_factory = sqlite3.Row
    out = con.execute(sql).fetchall()
    con.close()
    return out


def check_database(db):
    check(os.path.exists(db), "database %s exists" % db)
    columns = {r["name"]: r["type"] for r in rows(db, "PRAGMA table_info(runs)")}
    for name, kind in CUSTOM.items():
        check(columns.get(name) == kind, "runs.%s %s in %s (got %s)" % (name, kind, db, columns.get(name)))
    runs = rows(db, "SELECT p.name AS planner, r.*, e.straight_distance, e.problem FROM runs r "
                    "JOIN plannerConfigs p ON r.plannerid = p.id JOIN experiments e ON r.experimentid = e.id")
    names = {r["planner"].replace("control_", "").replace("geometric_", "") for r in runs}
    check(names == PLANNERS, "planners %s" % sorted(names))
    check(len(runs) == 16, "16 runs (2 problems x 4 planners x 2), got %d" % len(runs))
    for r in runs:
        name = r["planner"]
        if not r["solved"]:
            check(r["kinodynamic_cost"] is None and r["valid"] == 0, "%s unsolved: NULL cost, not valid" % name)
            continue
        where = "%s problem %d" % (name, r["problem"])
        check(r["duration"] > 0 and r["effort"] >= 0 and r["soft_cost"] >= 0, where + ": duration, effort, soft cost")
        # rho = rho_c = 1 in smoke.yaml
        expected = r["effort"] + r["duration"] + r["soft_cost"]
        check(math.isclose(r["kinodynamic_cost"], expected, rel_tol=1e-9), where + ": cost = J + T + J_c")
        check(r["path_length"] >= r["straight_distance"] - 0.11, where + ": path at least the straight distance")
        check(r["max_speed"] <= 0.75 + 1e-6 or not r["within_limits"], where + ": speed within max_vel_x")
        check(r["min_clearance"] >= 0, where + ": clearance")
        check(r["valid"] == (1 if (r["collision_free"] and r["within_limits"]) else 0), where + ": valid flag")
        if name in ("control_kinodynamic_astar", "geometric_grid_astar"):
            check(r["valid"] == 1, where + ": valid")
            check(r["speed_violation"] <= 1e-9 and r["acceleration_violation"] <= 1e-9, where + ": no violation")
    return runs


def main():
    kinonav, smoke, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    whole, sharded = os.path.join(work, "whole"), os.path.join(work, "sharded")

    out = run([kinonav, "bench", smoke, "--out", whole]).stdout
    check("kinodynamic_astar" in out and "database" in out, "summary printed")
    runs = check_database(os.path.join(whole, "smoke.db"))
    summary = open(os.path.join(whole, "summary.md")).read()
    for p in PLANNERS:
        check(("| %s |" % p) in summary, "summary.md lists " + p)
    logs = sorted(f for f in os.listdir(os.path.join(whole, "logs")) if f.endswith(".log"))
    check(len(logs) == 8, "8 logs (2 problems x 4 groups)")
    # Beside each log the solutions the viewer draws (BenchmarkRunner.h, solutionPathsFile).
    check(sorted(f for f in os.listdir(os.path.join(whole, "logs")) if f.endswith(".log.paths.json")) == [f + ".paths.json" for f in logs],
          "a .paths.json beside every log")
    check(os.path.isfile(os.path.join(whole, "view.html")), "the viewer page view.html")

    for shard in ("0/2", "1/2"):
        run([kinonav, "bench", smoke, "--out", sharded, "--shard", shard, "--no-plots"])
    check(not os.path.exists(os.path.join(sharded, "smoke.db")), "no database before --merge")
    run([kinonav, "bench", smoke, "--out", sharded, "--merge", "--no-plots"])
    merged = check_database(os.path.join(sharded, "smoke.db"))
    key = lambda r: (r["planner"], r["problem"])
    ka = lambda rs: sorted((key(r), r["kinodynamic_cost"]) for r in rs if "kinodynamic_astar" in r["planner"])
    check(ka(runs) == ka(merged), "Kinodynamic A* (deterministic) gives the same costs whole and sharded")

    bad = os.path.join(work, "bad.yaml")
    with open(bad, "w") as f:
        f.write(open(smoke).read() + "\nwarp_factor: 9\n")
    err = run([kinonav, "bench", bad, "--out", os.path.join(work, "bad")], expect=2).stderr
    check("warp_factor" in err and bad in err, "bad input names the file and field: " + err.strip())

    if failures:
        sys.exit("%d check(s) failed" % len(failures))
    print("smoke benchmark OK")


if __name__ == "__main__":
    main()
