#!/usr/bin/env python3
"""The platoon over ROS, end to end: a master on a free port, the simulator node and one follower
node per vehicle as separate processes, a lockstep run in simulated time, then

  - no funnel violation, collision, connectivity break or NaN command (the simulator's summary.json);
  - decentralization: each follower subscribes to its own camera topics (and /clock) only, as the
    master's topic graph shows;
  - each follower's image-in -> cmd_vel-out latency (median, p99) against its tracker's time.

With --outage I:FROM:TO the simulator withholds follower I's images for FROM <= t < TO [s]: then
the run checks the follower's watchdog instead of the guarantees (a stopped follower leaves its
funnel): zero commands from hold_s after the last image until the images resume, and tracking again
after they do.

Every process is stopped by its PID. ROS_HOME and ROS_LOG_DIR are in the work directory.
  platoon_over_ros.py --bin BUILD/ros --work DIR [--followers 3] [--duration 20] [--scenario FILE]
                      [--set key=value ...] [--free-running] [--outage I:FROM:TO] [--twice]
"""
import argparse
import json
import os
import re
import signal
import socket
import subprocess
import sys
import time
import xmlrpc.client


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def wait_for_master(uri, seconds=20.0):
    master = xmlrpc.client.ServerProxy(uri)
    until = time.time() + seconds
    while time.time() < until:
        try:
            code, _, _ = master.getSystemState("/platoon_over_ros")
            if code == 1:
                return master
        except OSError:
            pass
        time.sleep(0.1)
    sys.exit("platoon_over_ros: the master did not come up on " + uri)


def stop(proc, name, seconds=15.0):
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=seconds)
        except subprocess.TimeoutExpired:
            print(f"platoon_over_ros: {name} ignored SIGINT, killed", file=sys.stderr)
            proc.kill()
            proc.wait()


def check_watchdog(results, outage):
    """Follower I's log rows during and after its camera outage."""
    import csv
    i, t0, t1 = outage.split(":")
    t0, t1 = float(t0), float(t1)
    with open(os.path.join(results, "scenario.yaml")) as f:
        hold = float(re.search(r"hold_s:\s*([0-9.eE+-]+)", f.read()).group(1))
    rows = [r for r in csv.DictReader(open(os.path.join(results, "log.csv"))) if r["follower"] == i]
    # The watchdog checks every 0.1 s and its command reaches the simulator a frame later.
    stopped = [r for r in rows if t0 + hold + 0.2 <= float(r["t"]) < t1]
    after = [r for r in rows if float(r["t"]) >= t1 + 0.5]
    failures = []
    moving = [r["t"] for r in stopped if float(r["v"]) != 0.0 or float(r["omega"]) != 0.0]
    if not stopped or moving:
        failures.append(f"robot{i}: not stopped during its outage (moving at t = {moving[:3]})")
    if not after or after[0]["status"] in ("lost_hold", "lost_stop"):
        failures.append(f"robot{i}: did not recover after its outage")
    print(f"watchdog robot{i}: stopped in all {len(stopped)} steps from {t0 + hold + 0.2:.2f} s to {t1} s, "
          f"status '{after[0]['status'] if after else '?'}' at {t1 + 0.5} s")
    return failures


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", required=True, help="directory with platoon_sim and platoon_follower")
    ap.add_argument("--work", required=True, help="work directory (results, ROS logs)")
    ap.add_argument("--followers", type=int, default=3)
    ap.add_argument("--duration", type=float, default=20.0)
    ap.add_argument("--scenario", default=None)
    ap.add_argument("--set", action="append", default=[], help="scenario override for every node")
    ap.add_argument("--free-running", action="store_true", help="real time instead of lockstep")
    ap.add_argument("--outage", default=None, help="I:FROM:TO, a camera outage of follower I [s]")
    ap.add_argument("--timeout", type=float, default=900.0, help="wall-clock limit of the run [s]")
    ap.add_argument("--twice", action="store_true",
                    help="run it twice (lockstep) and require byte-identical log.csv files")
    a = ap.parse_args()
    if not a.twice:
        failures = run(a, a.work)
    else:
        failures = run(a, os.path.join(a.work, "1")) + run(a, os.path.join(a.work, "2"))
        logs = [open(os.path.join(a.work, k, "results", "log.csv"), "rb").read() for k in ("1", "2")]
        if logs[0] != logs[1]:
            failures.append("the two lockstep runs logged different log.csv files")
        else:
            print(f"deterministic: the two runs' log.csv are identical ({len(logs[0])} bytes)")
    for f in failures:
        print("FAILED: " + f, file=sys.stderr)
    if failures:
        print(f"(logs in {a.work})", file=sys.stderr)
    return 1 if failures else 0


def run(a, work):
    """One run in `work`; returns the failures."""
    os.makedirs(work, exist_ok=True)
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}", ROS_HOSTNAME="localhost",
               ROS_HOME=os.path.join(work, "ros_home"), ROS_LOG_DIR=os.path.join(work, "ros_log"),
               ROSCONSOLE_STDOUT_LINE_BUFFERED="1")
    logs = {}
    procs = []

    def start(name, cmd):
        logs[name] = open(os.path.join(work, name.replace("/", "_") + ".log"), "w")
        p = subprocess.Popen(cmd, env=env, stdout=logs[name], stderr=subprocess.STDOUT)
        procs.append((name, p))
        return p

    master_proc = start("rosmaster", ["rosmaster", "--core", "-p", str(port)])
    failures = []
    try:
        master = wait_for_master(env["ROS_MASTER_URI"])
        master.setParam("/platoon_over_ros", "/use_sim_time", True)
        common = [f"_followers:={a.followers}", f"_duration_s:={a.duration}"]
        if a.scenario:
            common.append(f"_scenario:={a.scenario}")
        for kv in a.set:  # roscpp reads _name:=value as one scalar: one parameter per key
            key, _, value = kv.partition("=")
            common.append(f"_{key.replace('.', '/')}:={value}")
        results = os.path.join(work, "results")
        outage = []
        if a.outage:
            i, t0, t1 = a.outage.split(":")
            outage = [f"_outage_follower:={int(i)}", f"_outage_from_s:={float(t0)}", f"_outage_to_s:={float(t1)}"]
        sim = start("platoon_sim", [os.path.join(a.bin, "platoon_sim"), f"_output:={results}", "_force:=true",
                                    f"_lockstep:={'false' if a.free_running else 'true'}"] + outage + common)
        followers = []
        for i in range(1, a.followers + 1):
            followers.append(start(f"robot{i}", [os.path.join(a.bin, "platoon_follower"), f"__ns:=/robot{i}"]
                                   + [c for c in common if not c.startswith("_followers") and
                                      not c.startswith("_duration")]))
        start_time = time.time()
        while sim.poll() is None and time.time() - start_time < a.timeout:
            for name, p in procs[2:]:
                if p.poll() is not None:
                    failures.append(f"{name} exited early with {p.returncode}")
            if failures:
                break
            time.sleep(0.2)
        wall = time.time() - start_time
        if sim.poll() is None:
            failures.append(f"platoon_sim still running after {a.timeout} s")
        elif sim.returncode != 0:
            failures.append(f"platoon_sim exited with {sim.returncode}")

        # Decentralization: the master's graph while the followers are still up.
        _, _, (pubs, subs, _) = master.getSystemState("/platoon_over_ros")

        def by_node(graph):
            nodes_topics = {}
            for topic, nodes in graph:
                for n in nodes:
                    nodes_topics.setdefault(n, set()).add(topic)
            return nodes_topics

        subscribed, published = by_node(subs), by_node(pubs)
        for i in range(1, a.followers + 1):
            node = f"/robot{i}/platoon_follower"
            own_in = {f"/robot{i}/camera/image_raw", f"/robot{i}/camera/camera_info", "/clock"}
            own_out = {f"/robot{i}/cmd_vel", f"/robot{i}/measurement", f"/robot{i}/funnel", "/rosout"}
            got_in, got_out = subscribed.get(node, set()), published.get(node, set())
            if got_in != own_in:
                failures.append(f"{node} subscribes to {sorted(got_in)}, expected {sorted(own_in)}")
            elif got_out != own_out:
                failures.append(f"{node} publishes {sorted(got_out)}, expected {sorted(own_out)}")
            else:
                print(f"decentralized: {node} subscribes to {', '.join(sorted(got_in))} only, "
                      f"publishes under /robot{i} only")
    finally:
        for name, p in reversed(procs):
            stop(p, name)
        for f in logs.values():
            f.close()

    m = re.search(r"lockstep round trip ([0-9.e+-]+) ms median, ([0-9.e+-]+) ms p99", 
                  open(os.path.join(work, "platoon_sim.log")).read())
    if m:
        print(f"lockstep round trip (frames out -> every answer in): {float(m.group(1)):.2f} ms median, "
              f"{float(m.group(2)):.2f} ms p99")
    for i in range(1, a.followers + 1):
        text = open(os.path.join(work, f"robot{i}.log")).read()
        m = re.search(r"image in -> cmd_vel out ([0-9.]+) ms median, ([0-9.]+) ms p99; tracker ([0-9.]+) ms", text)
        if m:
            print(f"latency robot{i}: image in -> cmd_vel out {m.group(1)} ms median, {m.group(2)} ms p99 "
                  f"(tracker alone {m.group(3)} ms median)")
        else:
            failures.append(f"robot{i}: no latency report in its log")
    summary_path = os.path.join(work, "results", "summary.json")
    if os.path.exists(summary_path):
        s = json.load(open(summary_path))
        steps = round(a.duration * s["control_rate_hz"])
        print(f"run: {s['followers']} followers, {s['duration_s']} s simulated in {wall:.1f} s wall; "
              f"funnel violations {s['funnel_violations']}, collisions {s['collisions']}, "
              f"connectivity breaks {s['connectivity_breaks']}, nan commands {s['nan_commands']}, "
              f"frames lost {s['frames_marker_lost']} of {s['follower_steps']}")
        if a.outage:
            failures += check_watchdog(os.path.join(work, "results"), a.outage)
        for key in ("nan_commands",) if a.outage else ("funnel_violations", "collisions", "connectivity_breaks",
                                                         "nan_commands"):
            if s[key] != 0:
                failures.append(f"summary.json: {key} = {s[key]}")
        if s["steps"] != steps or s["follower_steps"] != steps * a.followers:
            failures.append(f"summary.json: {s['steps']} steps, {s['follower_steps']} follower steps; "
                            f"expected {steps} and {steps * a.followers}")
    else:
        failures.append("no summary.json from platoon_sim")
    return failures


if __name__ == "__main__":
    sys.exit(main())
