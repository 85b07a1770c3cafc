#!/usr/bin/env python3
"""Plan on a map with kinonav and plot the costmap, the path (coloured by speed) and the speed profile.

    PYTHONPATH=build/python python3 examples/python/plan_and_plot.py --out plan.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import kinonav  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--map", default=kinonav.data_path("maps", "polygon_world_30m.yaml"))
    ap.add_argument("--robot", default=kinonav.data_path("robots", "jueying_mini.yaml"))
    ap.add_argument("--start", default="2.2,2.2", help="x,y[,yaw[,vx,vy]]")
    ap.add_argument("--goal", default="27.8,27.8", help="x,y[,yaw]")
    ap.add_argument("--planner", default="kinodynamic_astar")
    ap.add_argument("--teb", action="store_true", help="refine with the TEB back end")
    ap.add_argument("--out", default="plan.png")
    args = ap.parse_args()

    grid = kinonav.load_map(args.map)
    robot = kinonav.load_robot(args.robot)
    costmap = grid.costmap(robot)
    start = tuple(float(v) for v in args.start.split(","))
    goal = tuple(float(v) for v in args.goal.split(","))
    plan = kinonav.plan(costmap, robot, start=start, goal=goal, planner=args.planner,
                        optimize="teb" if args.teb else None)
    traj, report = plan.trajectory, plan.report
    print(f"{report['planner']} ({report['model']}): {report['status']}, {report['duration_s']:.1f} s, "
          f"{report['length_m']:.1f} m, planned in {1e3 * report['planning_time_s']:.0f} ms")

    fig, (ax_map, ax_speed) = plt.subplots(1, 2, figsize=(14, 6.5), gridspec_kw={"width_ratios": [1, 1.2]})
    # Costmap: 0 free .. 252 inflated, 253 inscribed, 254 lethal, 255 unknown; row 0 is the map's bottom.
    ax_map.imshow(costmap.cells, origin="lower", extent=costmap.extent, cmap="Greys", vmin=0, vmax=255)
    speed = np.hypot(traj["vx"], traj["vy"])
    points = ax_map.scatter(traj["x"], traj["y"], c=speed, s=4, cmap="viridis", vmin=0, vmax=robot.max_speed)
    ax_map.plot(*start[:2], "go", label="start")
    ax_map.plot(*goal[:2], "r*", markersize=12, label="goal")
    fig.colorbar(points, ax=ax_map, shrink=0.8, label="speed [m/s]")
    ax_map.set(title=f"{report['planner']} on {grid.source.split('/')[-1]}", xlabel="x [m]", ylabel="y [m]")
    ax_map.legend(loc="upper left")

    # Speed profile in the body frame against the robot file's limits.
    c, s = np.cos(traj["yaw"]), np.sin(traj["yaw"])
    forward, lateral = c * traj["vx"] + s * traj["vy"], -s * traj["vx"] + c * traj["vy"]
    ax_speed.plot(traj["t"], speed, label="|v| [m/s]", color="k")
    ax_speed.plot(traj["t"], forward, label="forward vx [m/s]")
    ax_speed.plot(traj["t"], lateral, label="lateral vy [m/s]")
    ax_speed.plot(traj["t"], traj["wz"], label="yaw rate wz [rad/s]", alpha=0.7)
    for limit, style in [(robot.max_vel_x, "--"), (robot.max_vel_y, ":"), (-robot.max_vel_y, ":")]:
        ax_speed.axhline(limit, color="grey", linestyle=style, linewidth=1)
    ax_speed.set(title="speed profile (dashed: max_vel_x, dotted: max_vel_y)", xlabel="t [s]")
    ax_speed.legend(loc="lower right")
    ax_speed.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
