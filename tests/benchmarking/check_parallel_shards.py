#!/usr/bin/env python3
"""`kinonav bench` scaled out with GNU parallel gives the single-process database, row for row.

usage: check_parallel_shards.py KINONAV BENCH_YAML WORK_DIR [SHARDS]

Runs BENCH_YAML once in one process, then as SHARDS shards (default 4) through GNU parallel
(`parallel -j 2 ... --shard {}/N ::: 0 .. N-1`) into one folder, merges them with --merge, and
compares the two Planner Arena databases: the same experiments (apart from their times, host and
date), the same planner configurations, and the same runs with every column equal apart from the
measured ones (time, memory) and the row ids.
"""
import os
import shutil
import sqlite3
import subprocess
import sys

# Columns that measure the machine, not the planner, or that number rows in insertion order.
# `setup` is OMPL's printout of the space information: it holds memory addresses, sampling rates
# per second, a process-wide space counter (RealVectorSpace8) and the valid-state probability that
# OMPL estimates by sampling with the process's random generator, so it differs by process.
EXPERIMENT_IGNORED = {"id", "totaltime", "hostname", "cpuinfo", "date", "version", "setup"}
RUN_IGNORED = {"id", "experimentid", "plannerid", "time", "memory"}


def run(args):
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        print(p.stdout, p.stderr)
        sys.exit("command %s exited %d" % (" ".join(args), p.returncode))
    return p


def experiments(db):
    con = sqlite3.connect(db)
    con.row_factory = sqlite3.Row
    exps = {}
    for r in con.execute("SELECT * FROM experiments"):
        key = (r["problem"], r["planner_group"])
        exps[r["id"]] = (key, {k: r[k] for k in r.keys() if k not in EXPERIMENT_IGNORED})
    runs = {}
    for r in con.execute("SELECT p.name AS planner, r.* FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                         "ORDER BY r.id"):
        key = exps[r["experimentid"]][0] + (r["planner"],)
        runs.setdefault(key, []).append({k: r[k] for k in r.keys() if k not in RUN_IGNORED})
    # A planner's settings without OMPL's default projection cell sizes, which OMPL computes by
    # sampling the space with the process's random generator (the planners here do not use them).
    configs = sorted({(r[0], ";".join(line for line in r[1].split(";") if "projection.cellsize." not in line))
                      for r in con.execute("SELECT name, settings FROM plannerConfigs")})
    con.close()
    return {key: cols for key, cols in exps.values()}, runs, configs


def main():
    kinonav, bench, work = sys.argv[1:4]
    shards = int(sys.argv[4]) if len(sys.argv) > 4 else 4
    parallel = shutil.which("parallel")
    if parallel is None:
        sys.exit("GNU parallel is not installed (Debian package 'parallel', scripts/debian-packages.txt)")
    name = os.path.splitext(os.path.basename(bench))[0]
    shutil.rmtree(work, ignore_errors=True)
    whole, sharded = os.path.join(work, "whole"), os.path.join(work, "sharded")

    run([kinonav, "bench", bench, "--out", whole, "--no-plots", "--quiet"])
    run([parallel, "--will-cite", "--halt", "now,fail=1", "-j", "2",
         kinonav, "bench", bench, "--out", sharded, "--shard", "{}/%d" % shards, "--no-plots", "--quiet",
         ":::"] + [str(i) for i in range(shards)])
    run([kinonav, "bench", bench, "--out", sharded, "--merge", "--no-plots", "--quiet"])

    a_exps, a_runs, a_configs = experiments(os.path.join(whole, name + ".db"))
    b_exps, b_runs, b_configs = experiments(os.path.join(sharded, name + ".db"))
    failures = []
    if a_configs != b_configs:
        failures.append("planner configurations differ: %s vs %s" % (a_configs, b_configs))
    if sorted(a_exps) != sorted(b_exps):
        failures.append("experiments differ: %s vs %s" % (sorted(a_exps), sorted(b_exps)))
    for key in sorted(set(a_exps) & set(b_exps)):
        if a_exps[key] != b_exps[key]:
            diff = {k: (a_exps[key][k], b_exps[key].get(k)) for k in a_exps[key] if a_exps[key][k] != b_exps[key].get(k)}
            failures.append("experiment %s differs: %s" % (key, diff))
    if sorted(a_runs) != sorted(b_runs):
        failures.append("run groups differ: %s vs %s" % (sorted(a_runs), sorted(b_runs)))
    compared = 0
    for key in sorted(set(a_runs) & set(b_runs)):
        if len(a_runs[key]) != len(b_runs[key]):
            failures.append("%s: %d runs whole, %d sharded" % (key, len(a_runs[key]), len(b_runs[key])))
            continue
        for i, (ra, rb) in enumerate(zip(a_runs[key], b_runs[key])):
            compared += 1
            diff = {k: (ra[k], rb.get(k)) for k in ra if ra[k] != rb.get(k)}
            if diff:
                failures.append("%s run %d differs: %s" % (key, i, diff))
    expected_runs = sum(len(v) for v in a_runs.values())
    if expected_runs == 0:
        failures.append("the whole run wrote no runs")
    for f in failures:
        print("FAIL:", f[:600])
    if failures:
        sys.exit("%d difference(s) between the single-process and the sharded database" % len(failures))
    print("%d experiments and %d runs equal (apart from times) whole and as %d parallel shards"
          % (len(a_exps), compared, shards))


if __name__ == "__main__":
    main()
