#!/usr/bin/env python3
"""Regenerates the seed corpora of the file-parser fuzz targets (tests/fuzz/corpus/<target>/).

Small inputs only: images are 12 x 9 crops of the project's own maps/polygon_world_20m.pgm
(never the shared maps), written as PGM P5/P2 and as PNG of several colour types and depths;
robots, scenarios and trajectories are small edits of the project's own files.
"""
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CORPUS = os.path.join(HERE, "corpus")


def put(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def read_pgm(path):
    data = open(path, "rb").read()
    tokens, pos = [], 2
    while len(tokens) < 3:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        tokens.append(int(data[start:pos]))
    w, h, _ = tokens
    raster = data[pos + 1:pos + 1 + w * h]
    return w, h, raster


def crop(w, raster, x0, y0, cw, ch):
    return [[raster[(y0 + r) * w + x0 + c] for c in range(cw)] for r in range(ch)]


def pgm_p5(rows, maxval=255):
    return b"P5\n# crop\n%d %d\n%d\n" % (len(rows[0]), len(rows), maxval) + bytes(v for r in rows for v in r)


def pgm_p2(rows):
    body = "\n".join(" ".join(str(v) for v in r) for r in rows)
    return ("P2\n%d %d\n255\n" % (len(rows[0]), len(rows)) + body + "\n").encode()


def png(rows_bytes, width, height, color_type, depth, extra_chunks=b""):
    def chunk(kind, payload):
        return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + r for r in rows_bytes)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, color_type, 0, 0, 0))
            + extra_chunks + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def main():
    w, h, raster = read_pgm(os.path.join(ROOT, "maps", "polygon_world_20m.pgm"))
    # A crop that holds free, occupied and (after editing) unknown cells.
    rows = None
    for y0 in range(0, h - 9, 7):
        for x0 in range(0, w - 12, 7):
            c = crop(w, raster, x0, y0, 12, 9)
            flat = [v for r in c for v in r]
            if 0 in flat and 254 in flat:
                rows = c
                break
        if rows:
            break
    rows[0][0] = 205
    cw, ch = len(rows[0]), len(rows)

    put("pgm", "crop_p5", pgm_p5(rows))
    put("pgm", "crop_p2", pgm_p2(rows))
    put("pgm", "maxval_100", pgm_p5([[min(v, 100) for v in r] for r in rows], 100))
    put("pgm", "one_pixel", b"P5 1 1 255 \xfe")
    put("pgm", "truncated", pgm_p5(rows)[:-5])
    put("pgm", "comment_everywhere", b"P2#a\n2#b\n1#c\n255#d\n0 254\n")

    gray8 = [bytes(r) for r in rows]
    gray_png = png(gray8, cw, ch, 0, 8)
    put("png", "gray8", gray_png)
    put("png", "gray16", png([b"".join(struct.pack(">H", v * 257) for v in r) for r in rows], cw, ch, 0, 16))
    put("png", "gray1", png([bytes([0b10110000]) for _ in range(3)], 4, 3, 0, 1))
    put("png", "rgb8", png([bytes(v for x in r for v in (x, x, x)) for r in rows], cw, ch, 2, 8))
    put("png", "rgba8", png([bytes(v for x in r for v in (x, x, x, 255 if x else 128)) for r in rows], cw, ch, 6, 8))
    put("png", "graya8", png([bytes(v for x in r for v in (x, 255)) for r in rows], cw, ch, 4, 8))
    plte = struct.pack(">I", 6) + b"PLTE" + b"\x00\x00\x00\xfe\xfe\xfe"
    plte += struct.pack(">I", zlib.crc32(b"PLTE\x00\x00\x00\xfe\xfe\xfe") & 0xFFFFFFFF)
    put("png", "palette", png([bytes([0, 1, 1]), bytes([1, 0, 1])], 3, 2, 3, 8, plte))
    put("png", "truncated", gray_png[:len(gray_png) // 2])
    put("png", "crop_p5", pgm_p5(rows))

    yaml = ("image: map.img\nmode: {mode}\nresolution: 0.05\norigin: [-1.5, 2.0, 0]\nnegate: {neg}\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    put("ros_map", "trinary_pgm", yaml.format(mode="trinary", neg=0).encode() + b"\0" + pgm_p5(rows))
    put("ros_map", "scale_png", yaml.format(mode="scale", neg=1).encode() + b"\0" +
        png([bytes(v for x in r for v in (x, 255 if x else 128)) for r in rows], cw, ch, 4, 8))
    put("ros_map", "raw_p2", yaml.format(mode="raw", neg=0).encode() + b"\0" + pgm_p2(rows))
    put("ros_map", "own_map_yaml", open(os.path.join(ROOT, "maps", "polygon_world_20m.yaml"), "rb").read()
        .replace(b"polygon_world_20m.pgm", b"map.img") + b"\0" + pgm_p5(rows))

    grid = "".join("".join("@" if v == 0 else ("." if v == 254 else "T") for v in r) + "\n" for r in rows)
    put("movingai", "crop", "type octile\nheight %d\nwidth %d\nmap\n" % (ch, cw) + grid)
    put("movingai", "width_first_crlf", ("type octile\nwidth %d\nheight %d\nmap\n" % (cw, ch) + grid).replace("\n", "\r\n"))
    put("movingai", "tiny", "type octile\nheight 1\nwidth 3\nmap\n.GS\n\n")

    for name in ("jueying_mini", "point", "unitree_go1"):
        put("robot", name, open(os.path.join(ROOT, "robots", name + ".yaml"), "rb").read())
    put("robot", "flow_style", "{name: r, max_vel_x: 1, max_vel_x_backwards: 0.5, max_vel_y: 0.5, max_vel_theta: 1,"
        " acc_lim_x: 1, acc_lim_y: 1, acc_lim_theta: 1, footprint: [[0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2], [0.3, -0.2]]}\n")

    header = "t,x,y,yaw,vx,vy,wz,ax,ay\n"
    put("trajectory", "three_samples", header + "0,0,0,0,0.5,0,0,1,0\n0.5,0.125,0,0,0.5,0,0,0,0\n1,0.375,0,0,0.5,0,0.1,0,0\n")
    put("trajectory", "crlf_blank", (header + "0,1e-3,-2.5,3.14159,0,0,0,0,0\n\n2.5,1,2,3,4,5,6,7,8\n").replace("\n", "\r\n"))
    put("trajectory", "header_only", header)

    scenario = open(os.path.join(ROOT, "scenarios", "default.yaml")).read()
    scenario = scenario.replace("../maps/polygon_world_30m.yaml", "scenario.yaml").replace("../robots/jueying_mini.yaml", "scenario.yaml")
    put("scenario", "default", scenario)
    put("scenario", "via_points", "map: scenario.yaml\nrobot: scenario.yaml\nstart: {x: 1, y: 1}\n"
        "via_points: [{x: 2, y: 2, yaw: 0, dwell: 1}, {x: 3, y: 1, yaw: 1.5}]\n"
        "world: {unknown_cells: free, remove: [{disc: {center: [1, 2], radius: 0.5}}],"
        " add: [{polygon: [[0, 0], [1, 0], [0, 1]]}]}\n"
        "moving_obstacles: [{box: {size: [0.5, 0.5]}, start: [1, 1], velocity: [0.1, 0]}]\n"
        "planner: {name: grid_astar, params: {weight: 2}}\n"
        "local_planner: {horizon_distance: 5, controller: {lookahead: 0.5}}\n"
        "costmap: {inflation_radius: 0.5}\nrobot_sim: {time_constant: 0.1}\ntime_limit: 30\nseed: 7\n")


if __name__ == "__main__":
    main()
