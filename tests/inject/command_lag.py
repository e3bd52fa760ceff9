#!/usr/bin/env python3
"""How late the commands came, from a scenario run's LCM log: for each state,
the time from its arrival at the runner to the arrival of the command that
answers it (joint_command_t.state_seq), and those lags over the states just
before the legs' torque peak. Printed by the fault tests' drivers, so that a
failed real-time squat says whether its peak followed late commands (load,
a slow hop) rather than the drops themselves. Reports only; judges nothing.

    command_lag.py RUN_DIR RUN      (reads RUN.lcmlog, RUN.csv, summary.json)
"""
import csv
import json
import struct
import sys


def arrivals(log_path):
    """{state seq: receive time us} of the states and of the commands answering them."""
    states, commands = {}, {}
    with open(log_path, "rb") as f:
        data = f.read()
    at = 0
    while at + 28 <= len(data):  # lcm-logger event: sync, number, utime, channel and data sizes
        _, _, utime, channel_size, data_size = struct.unpack(">IqqII", data[at:at + 28])
        at += 28
        channel = data[at:at + channel_size].decode()
        message = data[at + channel_size:at + channel_size + data_size]
        at += channel_size + data_size
        # After the 8-byte fingerprint: robot_state_t's utime, seq;
        # joint_command_t's utime, seq, state_seq (lcmtypes/*.lcm).
        if channel.endswith("STATE"):
            states.setdefault(struct.unpack(">q", message[16:24])[0], utime)
        elif channel.endswith("COMMAND"):
            commands.setdefault(struct.unpack(">q", message[24:32])[0], utime)
    return states, commands


def main():
    run_dir, run = sys.argv[1], sys.argv[2]
    states, commands = arrivals(f"{run_dir}/{run}.lcmlog")
    lag = {s: (commands[s] - t) / 1000.0 for s, t in states.items() if s in commands}
    ordered = sorted(lag.values())
    if not ordered:
        print("command lag: no state answered in the log")
        return
    print(f"command lag (state to its command, at the runner): {len(states)} states, "
          f"{len(ordered)} answered; median {ordered[len(ordered) // 2]:.2f} ms, "
          f"p99 {ordered[int(0.99 * (len(ordered) - 1))]:.2f} ms, max {ordered[-1]:.2f} ms; "
          f"{sum(x > 2 for x in ordered)} over 2 ms, {sum(x > 5 for x in ordered)} over 5 ms")
    summary = json.load(open(f"{run_dir}/summary.json"))["runs"][run]
    peak = max(summary["torques"], key=lambda j: j["peak_abs_tau_nm"])
    rows = list(csv.DictReader(open(f"{run_dir}/{run}.csv")))
    seq = int(min(rows, key=lambda r: abs(float(r["t_s"]) - peak["t_s"]))["seq"])
    before = " ".join(f"{lag[s]:.1f}" if s in lag else "-" for s in range(seq - 20, seq + 1))
    print(f"peak {peak['joint']} {peak['peak_abs_tau_nm']:.2f} N m at {peak['t_s']:.3f} s "
          f"(seq {seq}); lags of the 20 states before it and its own, ms ('-' unanswered): "
          f"{before}")


if __name__ == "__main__":
    main()
