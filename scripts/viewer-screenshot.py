#!/usr/bin/env python3
"""Screenshot of a kinonav view.html in headless Chromium (how docs/viewer_run.png is made).

    python3 scripts/viewer-screenshot.py VIEW.html OUT.png [--time T] [--problem I] [--size 1400x900]

--time puts the slider of a plan or run view at T seconds; --problem selects a benchmark problem.
Exits 1 when the page reports an error."""

import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "browser"))
from headless_chromium import Chromium  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("page")
    ap.add_argument("out")
    ap.add_argument("--time", type=float)
    ap.add_argument("--problem", type=int)
    ap.add_argument("--size", default="1400x900")
    a = ap.parse_args()
    width, height = (int(v) for v in a.size.split("x"))
    with Chromium(width, height) as b:
        b.open(a.page)
        b.wait_for("window.kinonavViewer && (window.kinonavViewer.ready || window.kinonavViewer.errors.length > 0)")
        if a.time is not None:
            b.evaluate("window.kinonavViewer.setTime(%r)" % a.time)
        if a.problem is not None:
            b.evaluate("window.kinonavViewer.selectProblem(%d)" % a.problem)
        b.screenshot(a.out)
        errors = b.errors() + b.evaluate("window.kinonavViewer.errors")
    if errors:
        print("\n".join(errors), file=sys.stderr)
        return 1
    print(a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
