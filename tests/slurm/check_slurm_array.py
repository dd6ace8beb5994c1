"""tools/slurm/eval-array.sh on a real single-node Slurm: starts munged, slurmctld and slurmd on
localhost (private key, socket, ports and state in a temporary folder), submits a 4-task array over
the built-in scenes with a 2-point grid plus its merge job, and checks that the merged CSVs equal a
single-process run (replan times aside). Stops every daemon it started, whatever happens.

Exits 77 (ctest: skipped, not passed) when Slurm cannot be started here: not root, or the
slurm-wlm / munge packages missing.

  /usr/bin/python3 check_slurm_array.py GWDEBUG EVAL_ARRAY_SH OUT_DIR SCENES -- EVAL_OPTIONS...
"""

import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

from csv_lines import without_replan_times

SKIP = 77
DAEMONS = ["munged", "slurmctld", "slurmd"]
CLIENTS = ["sbatch", "sinfo", "scontrol", "scancel"]


def skip(why):
    print(f"skipped: {why}")
    sys.exit(SKIP)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(what, check, seconds, logs):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if check():
            return
        time.sleep(0.2)
    tails = "".join(f"\n--- {p}:\n{open(p).read()[-2000:]}" for p in logs if os.path.exists(p))
    sys.exit(f"error: {what} within {seconds} s{tails}")


def slurm_conf(tmp, host, cpus):
    return f"""ClusterName=gwtest
SlurmctldHost={host}(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
AuthType=auth/munge
AuthInfo=socket={tmp}/munge.socket
CredType=cred/munge
StateSaveLocation={tmp}/state
SlurmdSpoolDir={tmp}/spool
SlurmctldPidFile={tmp}/slurmctld.pid
SlurmdPidFile={tmp}/slurmd.pid
SlurmctldLogFile={tmp}/slurmctld.log
SlurmdLogFile={tmp}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName={host} NodeAddr=127.0.0.1 CPUs={cpus} State=UNKNOWN
PartitionName=gwtest Nodes={host} Default=YES MaxTime=30 State=UP
"""


def main():
    gwdebug, script, out = sys.argv[1], sys.argv[2], sys.argv[3]
    rest = sys.argv[4:]
    scenes, options = rest[:rest.index("--")], rest[rest.index("--") + 1:]
    if os.geteuid() != 0:
        skip("starting slurmctld and slurmd needs root")
    missing = [p for p in DAEMONS + CLIENTS if not shutil.which(p)]
    if missing:
        skip(f"{', '.join(missing)} not installed (Debian packages slurm-wlm and munge)")

    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    single = os.path.join(out, "single")
    subprocess.run([gwdebug, "eval", *scenes, *options, "--quiet", "--csv", single + ".csv",
                    "--per-frame", single + "_frames.csv"], check=True, stdout=subprocess.DEVNULL)

    # A short path: a Unix socket's path is at most 107 bytes.
    tmp = tempfile.mkdtemp(prefix="gwslurm-")
    os.chmod(tmp, 0o755)
    for d in ("state", "spool"):
        os.makedirs(os.path.join(tmp, d))
    with open(os.path.join(tmp, "munge.key"), "wb") as f:
        f.write(os.urandom(1024))
    os.chmod(os.path.join(tmp, "munge.key"), 0o600)
    host = socket.gethostname()
    conf = os.path.join(tmp, "slurm.conf")
    with open(conf, "w") as f:
        f.write(slurm_conf(tmp, host, os.cpu_count() or 1))
    env = dict(os.environ, SLURM_CONF=conf)
    logs = [os.path.join(tmp, n) for n in ("munged.log", "slurmctld.log", "slurmd.log")]
    started = []

    def start(args):
        log = open(os.path.join(tmp, os.path.basename(args[0]) + ".out"), "w")
        p = subprocess.Popen(args, env=env, stdout=log, stderr=subprocess.STDOUT,
                             start_new_session=True)
        started.append(p)
        return p

    try:
        start(["munged", "-F", "-f", f"--socket={tmp}/munge.socket", f"--key-file={tmp}/munge.key",
               f"--log-file={tmp}/munged.log", f"--pid-file={tmp}/munged.pid",
               f"--seed-file={tmp}/munged.seed"])
        wait_for("munged did not make its socket", lambda: os.path.exists(f"{tmp}/munge.socket"),
                 20, logs + [os.path.join(tmp, "munged.out")])
        start(["slurmctld", "-D", "-i", "-f", conf])
        start(["slurmd", "-D", "-f", conf])

        def node_idle():
            r = subprocess.run(["sinfo", "-h", "-o", "%T"], env=env, capture_output=True,
                               text=True)
            return r.returncode == 0 and r.stdout.strip() == "idle"

        wait_for("the node did not come up idle", node_idle, 60, logs)
        results = os.path.join(out, "array")
        started_at = time.monotonic()
        try:
            r = subprocess.run(["bash", script, "--tasks", "4", "--out", results, "--gwdebug",
                                gwdebug, "--sbatch", "--time=5", "--wait", *scenes, *options],
                               env=env, capture_output=True, text=True, timeout=240)
        except subprocess.TimeoutExpired:
            subprocess.run(["scancel", "--user=root"], env=env)
            sys.exit("error: the array and its merge did not finish within 240 s")
        if r.returncode != 0:
            merge_log = os.path.join(results, "logs", "merge.log")
            said = open(merge_log).read() if os.path.exists(merge_log) else ""
            sys.exit(f"error: eval-array.sh exited {r.returncode}: {r.stdout}{r.stderr}{said}")
        seconds = time.monotonic() - started_at
        with open(os.path.join(results, "logs", "merge.log")) as f:
            merge_said = f.read()
        for name, merged in (("single.csv", "table.csv"), ("single_frames.csv", "per_frame.csv")):
            a = without_replan_times(os.path.join(out, name))
            b = without_replan_times(os.path.join(results, merged))
            if a != b:
                sys.exit(f"error: Slurm's merged {merged} differs from the single run's {name}")
        found = merge_said.splitlines()[0]
        print(f"Slurm: 4 array tasks and the merge in {seconds:.1f} s; {found}; table.csv and "
              f"per_frame.csv equal the single run's (replan times aside)")
    finally:
        for p in reversed(started):
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p in reversed(started):
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
