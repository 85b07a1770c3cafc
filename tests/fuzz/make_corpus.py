#!/usr/bin/env python3
"""Regenerates the seed corpus tests/fuzz/corpus/packets/ (little-endian DeepRobotics packets).

Layouts as docs/driver-protocol.md: simple command {i32 code, i32 value, i32 type=0}, payload
command {i32 code, i32 size=8, i32 type=1, f64 value}, state {i32 2305, i32 152, i32 1, 19 x f64}.
"""
import math
import os
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "packets")


def simple(code, value=0, type_=0):
    return struct.pack("<iii", code, value, type_)


def payload(code, value, size=8, type_=1):
    return struct.pack("<iiid", code, size, type_, value)


def state(values, code=2305, size=152, type_=1):
    return struct.pack("<iii", code, size, type_) + struct.pack("<19d", *values)


def main():
    os.makedirs(OUT, exist_ok=True)
    odom = [12.5, 0.01, -0.02, 1.2, 0.0, 0.0, 0.3, 0.1, -0.05, 0.0,
            1.0, 2.0, 0.0, 0.4, 0.1, 0.0, 0.35, -0.2, 0.0]
    nan_x = list(odom)
    nan_x[10] = math.nan
    inf_v = list(odom)
    inf_v[16] = math.inf
    files = {
        "state_valid": state(odom),
        "state_zero": state([0.0] * 19),
        "state_nan_x": state(nan_x),
        "state_inf_vx_body": state(inf_v),
        "state_truncated": state(odom)[:100],
        "state_wrong_payload_size": state(odom, size=144),
        "state_wrong_type": state(odom, type_=0),
        "state_header_only": struct.pack("<iii", 2305, 152, 1),
        "cmd_vx": payload(320, 0.5),
        "cmd_vy": payload(325, -0.25),
        "cmd_yaw_rate": payload(321, 1.0),
        "cmd_vx_nan": payload(320, math.nan),
        "cmd_vx_wrong_size_field": payload(320, 0.5, size=4),
        "cmd_heartbeat": simple(0x21040001),
        "cmd_autonomous": simple(0x21010C03),
        "cmd_manual": simple(0x21010C02),
        "cmd_stand_toggle": simple(0x21010202),
        "cmd_soft_estop": simple(0x21020C0E),
        "cmd_unknown_code": simple(0x12345678),
        "empty": b"",
    }
    for name, data in files.items():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
