#!/usr/bin/env python3
# tests/fuzz/seed_corpora.py: writes the fuzz seeds (corpus/<target>/seed-*) and the sample stream
# files the mapping target reads (fixtures/), from the shipped scenarios, sweeps and sensor models
# and the layouts the tests write (tests/fit/test_log_input.cpp: ATI, Motive, ulog2csv;
# tests/study: sweeps; tests/fit/test_real_format_log.cpp: sensor-model layouts), and hand-made
# sensor-model and parameter files. Run once by
# hand from the repository root (again whenever scenarios/ changes: it replaces the seed-* files
# and keeps the rest of each corpus); the campaigns grow the corpora and -merge=1 minimises them
# (see README.md). Deterministic: the same files every time.
import math
import os
import re
import shutil

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FUZZ = os.path.join(ROOT, "tests", "fuzz")
SCEN = os.path.join(ROOT, "scenarios")


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="") as f:
        f.write(text)


def seed(target, name, text):
    write(os.path.join(FUZZ, "corpus", target, "seed-" + name), text)


def seed_bytes(target, name, data):
    path = os.path.join(FUZZ, "corpus", target, "seed-" + name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


def head(path, seconds, time_col=0):
    """The header and the rows of a shipped CSV whose time is below `seconds`."""
    with open(path) as f:
        lines = f.read().splitlines()
    out = [lines[0]]
    for line in lines[1:]:
        if float(line.split(",")[time_col]) < seconds:
            out.append(line)
    return "\n".join(out) + "\n"


HEADER = ("t,roll,pitch,contact_yaw,contact_pitch,thrust,torque_roll,torque_pitch,torque_yaw,force_normal,"
          "force_lateral,force_vertical,battery\n")


def canonical_rows(n, dt, t0=0.0):
    rows = []
    for k in range(n):
        t = t0 + k * dt
        rows.append(f"{t:g},{0.01 * math.sin(t):.6g},0.48,{0.1 * math.cos(t):.6g},0,15.5,0.01,0,0.02,7.2,0.1,0,16.1\n")
    return "".join(rows)


def ati(rows, counts, colon_meta=False):
    sep = ": " if colon_meta else ","
    o = [f"Start Time{sep}03/29/2023 06:23:40 PM\n", f"RDT Sample Rate{sep}1000\n", f"Force Units{sep}N\n",
         f"Counts per Unit Force{sep}{counts}\n", f"Torque Units{sep}N-m\n", f"Counts per Unit Torque{sep}{counts}\n",
         "Status (hex),RDT Sequence,F/T Sequence,Fx,Fy,Fz,Tx,Ty,Tz,Time\n"]
    for seq in range(1, rows + 1):
        if 20 < seq <= 23:
            continue  # lost packets
        t = seq / 1000.0
        fz = -(7.0 + math.sin(2 * math.pi * t))
        status = "0x00020000" if seq == 5 else "0x00000000"
        o.append(f"{status},{seq},{1000 + seq},{round(0.5 * counts)},{round(0.1 * counts)},{round(fz * counts)},0,0,"
                 f"{round(0.01 * counts)},06:23:40.{seq}\n")
    return "".join(o)


def motive(frames, occluded=(10, 13), units="Millimeters"):
    o = ["Format Version,1.23,Take Name,push_03,Capture Frame Rate,120.000000,Export Frame Rate,120.000000,"
         "Capture Start Time,2023-03-29 06.23.40.520 PM,Total Exported Frames,40,Rotation Type,Quaternion,"
         f"Length Units,{units},Coordinate Space,Global\n",
         "\n",
         ",Type,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body,Rigid Body Marker,"
         "Rigid Body Marker,Rigid Body Marker,Marker,Marker,Marker\n",
         ",Name,Box,Box,Box,Box,Box,Box,Box,Box:Marker1,Box:Marker1,Box:Marker1,Box:Marker2,Box:Marker2,Box:Marker2\n",
         ",ID,1,1,1,1,1,1,1,\"1\",\"1\",\"1\",9A1F,9A1F,9A1F\n",
         ",,Rotation,Rotation,Rotation,Rotation,Position,Position,Position,Position,Position,Position,Position,"
         "Position,Position\n",
         "Frame,Time (Seconds),X,Y,Z,W,X,Y,Z,X,Y,Z,X,Y,Z\n"]
    roll, pitch, yaw = 0.05, 0.3, -0.2
    cr, sr, cp, sp = math.cos(roll / 2), math.sin(roll / 2), math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    w = cr * cp * cy + sr * sp * sy
    x = sr * cp * cy - cr * sp * sy
    y = cr * sp * cy + sr * cp * sy
    z = cr * cp * sy - sr * sp * cy
    t = 0.0
    for f in range(frames):
        row = f"{f},{t:.6f}"
        if occluded[0] <= f < occluded[1]:
            row += ",,,,,,,,,,,,,"
        else:
            row += f",{x:.6f},{z:.6f},{-y:.6f},{w:.6f},-500.0,100.0,20.0,-480,120,22,-480,120,22"
        o.append(row + "\n")
        t += 0.008 if f % 2 == 0 else 0.009
    return "".join(o)


def ulog(rows):
    o = ["timestamp,rollspeed,q[0],q[1],q[2],q[3],delta_q_reset[0]\n"]
    for k in range(rows):
        o.append(f"{1000000 + k * 4000},0.01,{math.cos(0.1):.9f},0,{math.sin(0.1):.9f},0,0\n")
    return "".join(o)


def ulog_binary(samples, appended=False, cut=0):
    """A small raw ULog file (tests/fit/test_ulog.cpp's layout): a nested vec3, padding, two
    attitude instances, a remove and re-subscribe, a string, a dropout, a sync; with
    `appended` the last samples lie after a flag-bits appended-data offset; `cut` bytes cut off."""
    import struct

    def msg(t, payload):
        return struct.pack("<HB", len(payload), ord(t)) + payload

    def att(t_us, k):
        c, s_ = math.cos(0.01 * k), math.sin(0.01 * k)
        return struct.pack("<Q4f6fB", t_us, c, 0, 0, s_, 0.1, 0.2, 0.3, -0.1, -0.2, -0.3, k & 0xFF)

    head = b"ULog\x01\x12\x35\x01" + struct.pack("<Q", 1000000)
    flags = msg("B", bytes(8) + bytes([1 if appended else 0]) + bytes(7) + bytes(24))
    body = msg("I", bytes([16]) + b"char[3] sys_name" + b"PX4")
    body += msg("P", bytes([15]) + b"float MC_ROLL_P" + struct.pack("<f", 6.5))
    body += msg("F", b"vec3:float x;float y;float z;")
    body += msg("F", b"vehicle_attitude:uint64_t timestamp;float[4] q;vec3[2] rate;uint8_t counter;uint8_t[3] _padding0;")
    body += msg("A", struct.pack("<BH", 0, 3) + b"vehicle_attitude") + msg("A", struct.pack("<BH", 1, 7) + b"vehicle_attitude")
    body += msg("S", bytes([0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12]))
    for k in range(samples):
        body += msg("D", struct.pack("<H", 3) + att(2000000 + 4000 * k, k))
        if k % 4 == 0:
            body += msg("D", struct.pack("<H", 7) + att(2000100 + 4000 * k, k))
    body += msg("O", struct.pack("<H", 120)) + msg("L", b"6" + struct.pack("<Q", 2500000) + b"hello")
    body += msg("R", struct.pack("<H", 3)) + msg("A", struct.pack("<BH", 0, 4) + b"vehicle_attitude")
    tail = b"".join(msg("D", struct.pack("<H", 4) + att(3000000 + 4000 * k, k)) for k in range(samples // 4))
    data = head + flags + body
    if appended:
        offset = len(data) + 7  # a message cut off when logging stopped, then the appended data
        data = head + flags[:19] + struct.pack("<Q", offset) + bytes(16) + body + b"\x2a\x00D\x03\x00\x00\x00"
        assert len(data) == offset
    data += tail
    return data[:len(data) - cut]


def cdr(little, items):
    """A CDR message (cdr.hpp, C1-C4) of (format, value) items: struct formats aligned to their
    size, 's' a string (uint32 length with its NUL, then the bytes)."""
    import struct
    order = "<" if little else ">"
    out = bytearray([0, 1 if little else 0, 0, 0])
    for fmt, v in items:
        if fmt == "s":
            raw = v.encode() + b"\0"
            while (len(out) - 4) % 4:
                out.append(0)
            out += struct.pack(order + "I", len(raw)) + raw
            continue
        n = struct.calcsize(fmt)
        while (len(out) - 4) % n:
            out.append(0)
        out += struct.pack(order + fmt, v)
    return bytes(out)


def sqlite_bag(messages):
    """A rosbag2 sqlite3 database (bag format 5's tables) with one WrenchStamped topic; the
    bytes of the file as sqlite3 writes them (one page size, no journal left behind)."""
    import sqlite3
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "bag.db3")
        c = sqlite3.connect(path)
        c.execute("PRAGMA page_size = 1024")
        c.execute("CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL)")
        c.execute("CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
                  "serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL)")
        c.execute("CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,"
                  "timestamp INTEGER NOT NULL, data BLOB NOT NULL)")
        c.execute("INSERT INTO schema VALUES (3, 'humble')")
        c.execute("INSERT INTO topics VALUES (1, '/ft', 'geometry_msgs/msg/WrenchStamped', 'cdr', '')")
        for i, m in enumerate(messages):
            c.execute("INSERT INTO messages VALUES (?, 1, ?, ?)", (i + 1, 1000 + i, m))
        c.commit()
        c.close()
        with open(path, "rb") as f:
            return f.read()


def mcap(messages, chunked, summary):
    """An MCAP file (mcap.hpp, P1-P3) of WrenchStamped messages on one channel, in one
    uncompressed chunk (with its CRC-32) or as bare records, with or without a summary."""
    import struct
    import zlib

    def rec(op, content):
        return struct.pack("<BQ", op, len(content)) + content

    def s(t):
        return struct.pack("<I", len(t)) + t.encode()

    magic = b"\x89MCAP0\r\n"
    body = rec(0x03, struct.pack("<H", 1) + s("geometry_msgs/msg/WrenchStamped") + s("ros2msg") + s(""))
    body += rec(0x04, struct.pack("<HH", 1, 1) + s("/ft") + s("cdr") + struct.pack("<I", 0))
    for i, m in enumerate(messages):
        body += rec(0x05, struct.pack("<HIQQ", 1, i, 1000 + i, 1000 + i) + m)
    data = body
    if chunked:
        data = rec(0x06, struct.pack("<QQQI", 1000, 1000 + len(messages), len(body), zlib.crc32(body)) + s("")
                   + struct.pack("<Q", len(body)) + body)
    out = magic + rec(0x01, s("ros2") + s("seed")) + data
    if summary:
        out += rec(0x0F, struct.pack("<I", 0))
        out += rec(0x0B, struct.pack("<QHIIIIQQI", len(messages), 1, 1, 0, 0, 1 if chunked else 0, 1000,
                                     1000 + len(messages), 0))
    return out + rec(0x02, struct.pack("<QQI", 0, 0, 0)) + magic


def main():
    # The seeds are rewritten (a seed whose source is gone goes too); the corpora's other files,
    # what the campaigns found and -merge=1 kept, stay. The fixtures are all written here.
    corpus = os.path.join(FUZZ, "corpus")
    for target in sorted(os.listdir(corpus)) if os.path.isdir(corpus) else []:
        for name in sorted(os.listdir(os.path.join(corpus, target))):
            if name.startswith("seed-"):
                os.remove(os.path.join(corpus, target, name))
    shutil.rmtree(os.path.join(FUZZ, "fixtures"), ignore_errors=True)

    # Scenarios, sweeps and sensor models as shipped (a sweep file has `axes:`; a sensor model,
    # the second value of --lab-log, has top-level sensor, mocap, fc or estimate_offset keys and
    # no plant or controller).
    for name in sorted(os.listdir(SCEN)):
        if not name.endswith(".yaml"):
            continue
        with open(os.path.join(SCEN, name)) as f:
            text = f.read()
        top = set(re.findall(r"^([A-Za-z_]+):", text, re.M))
        if top & {"sensor", "mocap", "fc", "estimate_offset"} and not top & {"plant", "controller"}:
            seed("sensor_model", name, text)
        else:
            seed("sweep" if "axes" in top else "scenario", name, text)
    seed("scenario", "vehicle-file.yaml", "duration: 0.5\nvehicle: report-quadrotor.yaml\n")
    seed("scenario", "inline-vehicle.yaml",
         "duration: 0.5\nvehicle: {mass: 1.6, arm_length: 0.3, inertia: {roll: 0.03, contact_yaw: 0.5},"
         " friction: {static: 0.9, kinetic: 0.5}}\ncontroller: {type: contact, rate: 100, K: [[1, 2, 3, 4], [5, 6, 7, 8]],"
         " N: [1, 5]}\n")
    seed("scenario", "lqr.yaml",
         "controller:\n  type: contact\n  lqr: {Q: [1, 0, 1, 0], R: [[1, 0], [0, 5]], force_range: [2, 15]}\n"
         "  gains: {pitch_kp: 12.9, pitch_kd: 2.0, altitude_kp: 54, altitude_kd: 18}\n"
         "  model: {mass: 1.5}\ninitial: {contact_yaw: 0.1, roll_rate: -0.2}\n")
    seed("scenario", "contact-rate.yaml",
         "time_step: 0.0005\nintegrator: rk4\ncontroller: {type: contact-rate, rate: 50, inner_rate: 500,"
         " rate_loop: {roll_rate: 1, yaw_rate: 2, pitch_rate: 2}}\ndisturbance: {density: 0.01, axes: [roll, pitch]}\n"
         "output: {rate: 50, plots: false}\nseed: 7\ndivergence_angle: 0.8\n")
    seed("scenario", "baseline.yaml",
         "controller: {type: baseline, baseline: {position_kp: 2, yaw_kd: 0.2}}\n"
         "setpoints: {force: [[0, 2], [1, 2], [1, 5]], lateral: 0.2, altitude: 0.1}\ndisturbance: {sigma: 0.3}\n")
    seed("scenario", "spring.yaml",
         "plant: spring2d\nspring: {stiffness: 200000, damping: 50, bending_stiffness: 3}\n"
         "friction: {static: [[0, 0.8], [2, 0.1]], kinetic: 0.05, stick_velocity: 0.002}\n"
         "box2d: {velocity_iterations: 20, position_iterations: 5}\n"
         "controller: {type: wall-slide, release_below: 0.3, kp: 1.5, max_roll: 0.03}\n")
    seed("vehicle", "report-quadrotor.yaml", open(os.path.join(SCEN, "vehicles", "report-quadrotor.yaml")).read())
    seed("vehicle", "full.yaml",
         "name: full\nmass: 1.4\narm_mass: 0.2\narm_length: 0.335\ncontact_distance: 0.5\nmax_motor_thrust: 8.5\n"
         "yaw_moment_coefficient: 0.016\nend_effector_mass: 0.033\n"
         "inertia: {roll: 0.028, pitch: 0.028, yaw: 0.056, contact_yaw: 0.406, contact_pitch: 0.378}\n"
         "friction: {static: 0.8, kinetic: 0.6}\n")
    seed("sweep", "small.yaml",
         "name: small\nscenario:\n  duration: 1.0\n  saturation: true\n  disturbance: {power_dbw: 20}\n"
         "  output: {rate: 0}\nseed: 3\nseeds: 5\naxes:\n  - {key: setpoints.force, from: 24, to: 34, steps: 4}\n"
         "  - {key: controller.rate, values: [50, 25]}\n"
         "boundary: {axis: setpoints.force, metric: p_saturated, threshold: 0.5, tolerance: 0.5}\n")
    seed("sweep", "path-lhs.yaml",
         "scenario: base.yaml\ndesign: {latin_hypercube: 16}\nseeds: 2\naxes:\n"
         "  - {key: setpoints.force, from: 1, to: 30, steps: 2, scale: log}\n"
         "  - {key: setpoints.contact_yaw, values: [-0.1, 0.1]}\nclassify: {saturation_fraction: 0.1}\n")
    # Sensor models: each layout's keys, dropouts, a canonical model with every key, outliers.
    seed("sensor_model", "canonical-all-keys.yaml",
         "seed: 3\nestimate_offset: true\n"
         "sensor: {format: canonical, rate: 1000, clock_offset: 0.004, force_noise: 0.05, outlier_fraction: 0.01,"
         " outlier_size: 20}\n"
         "mocap: {rate: 250, clock_offset: -0.002, angle_noise: 0.002, rate_noise: 0.01, position_noise: 5e-4,"
         " slip_velocity_noise: 0.002}\nfc: {rate: 50, clock_offset: 0, command_noise: 0.01}\n")
    seed("sensor_model", "ati.yaml", "sensor: {format: ati_demo, rate: 500, clock_offset: -0.2, force_noise: 0.1,"
         " outlier_fraction: 0.05, outlier_size: 5}\n")
    seed("sensor_model", "motive.yaml",
         "mocap: {format: motive, rate: 100, clock_offset: 0, angle_noise: 0.001, position_noise: 1e-4,"
         " rigid_body: drone, contact_point: [0.5, 1.0, -0.2], contact_distance: 0.45}\n")
    seed("sensor_model", "ulog2csv-dropouts.yaml",
         "seed: 9\nfc:\n  format: ulog2csv\n  rate: 500\n  clock_offset: -10\n  command_noise: 0.001\n"
         "  thrust_scale: 30\n  torque_scale: [0.8, 0.8, 0.4]\n  jitter: 0.5\n  late_fraction: 0.1\n"
         "  dropouts: {every: 0.3, min: 0.1, max: 0.15}\n")
    seed("sensor_model", "all-layouts.yaml",
         "sensor: {format: ati_demo, rate: 1000, clock_offset: 0}\nmocap: {format: motive, rate: 200}\n"
         "fc: {format: ulog2csv, rate: 100, dropouts: {every: 0}}\n")
    # Parameter files (--params): both models' keys, free and fixed.
    seed("params", "report.yaml",
         "inertia_roll: {initial: 0.03}\ninertia_pitch: {initial: 0.03}\ninertia_contact_yaw: {initial: 0.4}\n"
         "inertia_contact_pitch: {fixed: 0.378}\nmu_static: {initial: 0.8}\nmu_kinetic: {fixed: 0.6}\n"
         "thrust_scale: {initial: 30}\ntorque_roll_scale: {fixed: 1}\ntorque_pitch_scale: {initial: 1}\n"
         "torque_yaw_scale: {fixed: 0.5}\n")
    seed("params", "multibody.yaml",
         "inertia_roll: {initial: 0.028}\ninertia_pitch: {fixed: 0.028}\ninertia_yaw: {initial: 0.056}\n"
         "mu_static: {initial: 0.9}\nmu_kinetic: {initial: 0.5}\nthrust_scale: {fixed: 40}\n"
         "torque_roll_scale: {fixed: 1}\ntorque_pitch_scale: {fixed: 1}\ntorque_yaw_scale: {fixed: 0.5}\n")
    seed("params", "flow.yaml", "inertia_roll:\n  initial: 0.03\nmu_static:\n  fixed: 0.8\n")
    seed("params", "empty-map.yaml", "{}  # every key optional\n")
    seed("mapping", "identification-log.yaml", open(os.path.join(SCEN, "identification-log", "log.yaml")).read()
         .replace("rate: 500", "rate: 500\nmin_segment: 0.1"))
    seed("mapping", "estimate.yaml",
         "rate: 250\nmax_gap: 0.05\nmin_segment: 0.1\nstreams:\n  sensor:\n    file: log_sensor.csv\n"
         "    time: time\n    clock_offset: estimate\n    max_offset: 0.05\n    columns:\n"
         "      force_normal: {column: force_normal, scale: 1, offset: 0}\n      force_lateral: force_lateral\n"
         "      force_vertical: force_vertical\n  mocap:\n    file: log_mocap.csv\n    time: {column: time, unit: s}\n"
         "    columns: {contact_yaw: contact_yaw, contact_pitch: contact_pitch, roll: roll, pitch: pitch}\n"
         "  fc:\n    file: log_fc.csv\n    time: {column: time}\n    clock_offset: 0\n"
         "    columns: {thrust: thrust, torque_roll: torque_roll, torque_pitch: torque_pitch, torque_yaw: torque_yaw}\n")
    seed("mapping", "formats.yaml",
         "min_segment: 0.01\nstreams:\n  ft:\n    file: ft.csv\n    format: ati\n"
         "    columns: {force_normal: {column: Fz, scale: -1}, force_lateral: Fy, force_vertical: Fx}\n"
         "  body:\n    file: take.csv\n    format: motive\n"
         "    quaternion: {w: Box/Rotation/W, x: Box/Rotation/X, y: Box/Rotation/Y, z: Box/Rotation/Z, frame: motive,"
         " wall_yaw: 0.1}\n    columns: {contact_pitch: \"Box:Marker2/Position/X\"}\n"
         "  att:\n    file: log_vehicle_attitude_0.csv\n    format: ulog2csv\n    clock_offset: -1\n"
         "    quaternion: {w: \"q[0]\", x: \"q[1]\", y: \"q[2]\", z: \"q[3]\", frame: frd}\n"
         "    columns: {thrust: rollspeed, torque_roll: rollspeed, torque_pitch: rollspeed,"
         " torque_yaw: rollspeed}\n")
    seed("canonical_log", "rows.csv", HEADER + canonical_rows(60, 0.01))
    seed("canonical_log", "gap.csv", HEADER + canonical_rows(20, 0.01) + canonical_rows(20, 0.01, 5.0))
    crlf = ("\"t\",roll,pitch,contact_yaw,contact_pitch,thrust,torque_roll,torque_pitch,torque_yaw,"
            "force_normal,force_lateral,force_vertical,\"note, with comma\"\r\n")
    for k in range(20):
        crlf += f"{k * 0.01:g},0,0.4,0,0,15,0,0,0,7,0,0,\"a,b\"\r\n"
    seed("canonical_log", "crlf-quoted.csv", crlf)
    seed("ati", "ft.csv", ati(40, 1000000))
    seed("ati", "colon-meta.csv", ati(30, 1000, colon_meta=True))
    seed("motive", "take.csv", motive(40))
    seed("motive", "take-metres.csv", motive(20, occluded=(0, 0), units="Meters"))
    seed("ulog2csv", "attitude.csv", ulog(40))
    seed_bytes("ulog", "log.ulg", ulog_binary(24))
    seed_bytes("ulog", "appended.ulg", ulog_binary(12, appended=True))
    seed_bytes("ulog", "cut.ulg", ulog_binary(8, cut=5))
    # ros_cdr: a NUL then a built-in type's index and its message, or a schema, NUL, message.
    wrench = [("i", 1726836632), ("I", 5), ("s", "bota")] + [("d", v) for v in (4.5, -0.25, 1e-3, 0, -7, 3.125)]
    seed_bytes("ros_cdr", "wrench-le.bin", b"\0\0" + cdr(True, wrench))
    seed_bytes("ros_cdr", "wrench-be.bin", b"\0\0" + cdr(False, wrench))
    joints = [("i", 1), ("I", 2), ("s", ""), ("I", 2), ("s", "a"), ("s", "b"), ("I", 1), ("d", 0.5), ("I", 0),
              ("I", 1), ("d", -1.0)]
    seed_bytes("ros_cdr", "joints.bin", b"\0\2" + cdr(True, joints))
    schema = ("builtin_interfaces/Time stamp\nuint8 level\nstring name\nfloat32[3] v\nint64[<=2] big\n"
              "================================================================================\n"
              "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n")
    log = [("i", 3), ("I", 4), ("B", 20), ("s", "rosout"), ("f", 1.0), ("f", 2.0), ("f", 3.0), ("I", 1), ("q", -9)]
    seed_bytes("ros_cdr", "schema.bin", schema.encode() + b"\0" + cdr(True, log))
    seed_bytes("sqlite_bag", "wrench.db3", sqlite_bag([cdr(True, wrench), cdr(False, wrench)]))
    seed_bytes("mcap", "chunked.mcap", mcap([cdr(True, wrench), cdr(True, wrench)], chunked=True, summary=True))
    seed_bytes("mcap", "plain.mcap", mcap([cdr(False, wrench)], chunked=False, summary=False))

    fx = os.path.join(FUZZ, "fixtures")
    log = os.path.join(SCEN, "identification-log")
    for name in ("log_sensor.csv", "log_mocap.csv", "log_fc.csv"):
        write(os.path.join(fx, name), head(os.path.join(log, name), 0.6))
    write(os.path.join(fx, "ft.csv"), ati(120, 1000000))
    write(os.path.join(fx, "take.csv"), motive(60))
    write(os.path.join(fx, "log_vehicle_attitude_0.csv"), ulog(60))


if __name__ == "__main__":
    main()
