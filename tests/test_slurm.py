"""The workflow on a real Slurm cluster: Debian's slurmctld + slurmd + munged, one node with two
CPUs on loopback, driven by the official Slurm executor plugin through `profiles/slurm`.

What a user meets on a cluster and a local run never shows: Slurm's scheduler and job states,
jobs started without a login shell in their own step (`srun`, SLURM_* variables stripped), a job
killed by `scancel`, and Slurm enforcing a job's time and memory. Select with `-m slurm`.

Job status comes from `squeue` (the plugin's `--slurm-status-command squeue`), not `sacct`: the
test cluster has no accounting database, and `squeue` knows every job's final state as long as
MinJobAge (set to 600 s here) outlasts the run; running slurmdbd with MariaDB for the test would
cost more start-up than the whole run.
"""

from __future__ import annotations

import fcntl
import os
import re
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import SBIN_PATH, TARGETS, TINY, make_workdir, missing_slurm_tools

MISSING = missing_slurm_tools()
pytestmark = [
    pytest.mark.slurm,
    pytest.mark.slow,
    pytest.mark.skipif(bool(MISSING), reason="Slurm test skipped: Debian's slurm-wlm and munge "
                       f"are not installed (missing: {', '.join(MISSING)}); "
                       "apt-get install slurm-wlm munge (.ci/run installs them)"),
]

# Slurm's client commands inside a job (the plugin's `srun` step) find the configuration only at
# its default place: the jobstep plugin strips SLURM_* variables, SLURM_CONF included.
SLURM_CONF = Path("/etc/slurm/slurm.conf")
OURS = "# One-node test cluster written by tests/test_slurm.py; removed when the test ends."
LOCK = Path("/tmp/cornering-slurm-test.lock")  # one test cluster per machine at a time
NODE = "cornering-node"
# The plugin polls squeue 2 s after a submission (default 40 s: a real cluster's pace), and then
# every 2 s (default 10 s): the one-node test cluster answers at once, and every job's
# completion is otherwise seen up to 10 s late along each chain of dependent jobs.
SLURM_ARGS = ["--workflow-profile", "profiles/slurm", "--slurm-status-command", "squeue",
              "--slurm-init-seconds-before-status-checks", "2",
              "--seconds-between-status-checks", "2", "--verbose"]
# One rule with values no rule declares, so a constant in the submission cannot pass for them.
OVERRIDES = ["--set-threads", "validation_table=2",
             "--set-resources", "validation_table:mem_mb=1500"]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run(*cmd: str, check: bool = True, timeout: float = 30) -> str:
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                          env={**os.environ, "PATH": SBIN_PATH})
    if check and proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {proc.returncode}: {proc.stderr.strip()}")
    return proc.stdout


def slurm_conf(tmp: Path, ctld_port: int, slurmd_port: int, mem_mb: int) -> str:
    host = socket.gethostname().split(".")[0]
    return f"""{OURS}
ClusterName=cornering
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={tmp}/munge/socket
StateSaveLocation={tmp}/state
SlurmdSpoolDir={tmp}/spool
SlurmctldPidFile={tmp}/slurmctld.pid
SlurmdPidFile={tmp}/slurmd.pid
SlurmctldLogFile={tmp}/slurmctld.log
SlurmdLogFile={tmp}/slurmd.log
# No cgroups on this kind of machine: processes tracked through /proc, no task binding.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
# Memory is a consumable resource, so --mem is a limit; the 1 s /proc sampling kills a step
# that goes over it (OverMemoryKill), which works without cgroups.
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
JobAcctGatherType=jobacct_gather/linux
JobAcctGatherFrequency=task=1
JobAcctGatherParams=OverMemoryKill
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
# squeue keeps a finished job's state for MinJobAge seconds: the plugin reads it from there.
MinJobAge=600
KillWait=2
ReturnToService=2
NodeName={NODE} NodeHostname={host} NodeAddr=127.0.0.1 CPUs=2 RealMemory={mem_mb} State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
"""


def machine_mem_mb() -> int:
    for line in Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemTotal:"):
            return int(line.split()[1]) // 1024
    return 0


def log_tails(tmp: Path) -> str:
    out = []
    for name in ("munge/log", "slurmctld.log", "slurmd.log"):
        p = tmp / name
        if p.exists():
            out.append(f"--- {name}\n" + "\n".join(p.read_text().splitlines()[-15:]))
    return "\n".join(out)


def stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """A one-node Slurm cluster for this module; torn down afterwards, also on failure."""
    LOCK.touch()
    with LOCK.open() as lock:
        deadline = time.time() + 1200
        while True:  # another checkout's test may hold the machine's cluster: wait for it
            try:
                fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.time() > deadline:
                    pytest.fail(f"{LOCK} held for 20 minutes by another Slurm test")
                time.sleep(2)
        if SLURM_CONF.exists() and not SLURM_CONF.read_text().startswith(OURS):
            pytest.skip(f"Slurm test skipped: {SLURM_CONF} exists, this machine is a Slurm "
                        "node already; the test does not touch a real cluster")
        mem_mb = min(8000, machine_mem_mb() // 2)
        if mem_mb < 4000:
            pytest.skip(f"Slurm test skipped: {machine_mem_mb()} MB of memory, 8000 needed")
        tmp = tmp_path_factory.mktemp("slurm")
        for d in ("state", "spool", "munge"):
            (tmp / d).mkdir(mode=0o700)
        procs: list[subprocess.Popen] = []
        try:
            key = tmp / "munge/munge.key"
            run("mungekey", "--create", "--keyfile", str(key))
            key.chmod(0o400)
            procs.append(subprocess.Popen(
                ["munged", "--foreground", "--force", f"--socket={tmp}/munge/socket",
                 f"--key-file={key}", f"--pid-file={tmp}/munge/pid", f"--log-file={tmp}/munge/log",
                 f"--seed-file={tmp}/munge/seed"], env={**os.environ, "PATH": SBIN_PATH},
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
            SLURM_CONF.parent.mkdir(parents=True, exist_ok=True)
            SLURM_CONF.write_text(slurm_conf(tmp, free_port(), free_port(), mem_mb))
            for cmd in (["slurmctld", "-D", "-i"], ["slurmd", "-D", "-N", NODE]):
                procs.append(subprocess.Popen(cmd, env={**os.environ, "PATH": SBIN_PATH},
                                              stdout=subprocess.DEVNULL,
                                              stderr=subprocess.DEVNULL))
            deadline = time.time() + 60
            while run("sinfo", "-h", "-N", "-o", "%T", check=False).strip() != "idle":
                if time.time() > deadline or any(p.poll() is not None for p in procs):
                    pytest.fail("the test cluster did not come up idle\n" + log_tails(tmp))
                time.sleep(0.5)
            yield tmp
        finally:
            jobs = run("squeue", "-h", "-o", "%i", check=False).split()
            if jobs:
                run("scancel", *jobs, check=False)
                deadline = time.time() + 20
                while (run("squeue", "-h", "-t", "RUNNING,COMPLETING", "-o", "%i", check=False)
                       .strip() and time.time() < deadline):
                    time.sleep(0.5)
            for proc in reversed(procs):
                stop(proc)
            if SLURM_CONF.exists() and SLURM_CONF.read_text().startswith(OURS):
                SLURM_CONF.unlink()


def slurm_snakemake(wd: Path, *args: str, targets=TARGETS, config: str = TINY,
                    log: Path | None = None) -> subprocess.Popen:
    """Start `snakemake --workflow-profile profiles/slurm` on the tiny config; output to `log`."""
    log = log or wd / "snakemake-slurm.log"
    cmd = [sys.executable, "-m", "snakemake", *targets, *SLURM_ARGS, "--replace-workflow-config",
           "--configfile", config, *args]
    with log.open("a") as out:
        return subprocess.Popen(cmd, cwd=wd, stdout=out, stderr=subprocess.STDOUT,
                                env={**os.environ, "PATH": SBIN_PATH})


def finish(proc: subprocess.Popen, timeout: float = 900) -> int:
    try:
        return proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.send_signal(signal.SIGINT)  # the plugin cancels its jobs on interrupt
        proc.wait(timeout=60)
        raise


def result_files(wd: Path) -> dict[str, bytes]:
    """Every file under results/ but the logs, by relative path."""
    root = wd / "results"
    return {str(p.relative_to(wd)): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file() and "logs" not in p.relative_to(root).parts}


def job_blocks(log: str) -> dict[int, dict]:
    """Snakemake's own account of each job it started: rule, wildcards, threads, resources."""
    jobs = {}
    for m in re.finditer(r"^(local)?rule (\w+):\n((?:    .*\n)+)", log, re.M):
        fields = dict(re.findall(r"^    (\w+): (.*)$", m.group(3), re.M))
        if "jobid" not in fields:
            continue
        res = dict(kv.split("=", 1) for kv in fields.get("resources", "").split(", ") if kv)
        jobs[int(fields["jobid"])] = {"rule": m.group(2), "local": bool(m.group(1)),
                                      "wildcards": fields.get("wildcards"),
                                      "threads": int(fields.get("threads", 1)), "resources": res}
    return jobs


def submissions(log: str) -> dict[int, str]:
    """Snakemake job id -> Slurm job id, from the plugin's submission lines."""
    return {int(a): b for a, b in
            re.findall(r"^Job (\d+) has been submitted with SLURM jobid (\d+)", log, re.M)}


def scontrol(jobid: str) -> dict[str, str]:
    text = run("scontrol", "show", "job", jobid)
    return dict(re.findall(r"(\S+?)=(\S*)", text))


def running_job(prefix: str, workdir: Path) -> tuple[str, str] | None:
    """A running Slurm job of the run in `workdir` whose comment (the plugin writes
    rule_<rule>_wildcards_<w>) starts with `prefix`: (job id, comment)."""
    for line in run("squeue", "-h", "-t", "RUNNING", "-o", "%i|%k|%Z", check=False).splitlines():
        jobid, comment, cwd = line.split("|", 2)
        if comment.startswith(prefix) and Path(cwd) == workdir:
            return jobid, comment
    return None


@pytest.fixture(scope="module")
def limits_run(cluster, tmp_path_factory):
    """Started first, so that its 1-2 minutes of waiting for Slurm's time limit overlap the main
    run: jobs over their memory or time (see the last test)."""
    wd = make_workdir(tmp_path_factory.mktemp("slurm-limits"))
    (wd / "limits.smk").write_text(LIMITS_SNAKEFILE)
    log = wd / "limits.log"
    proc = slurm_snakemake(wd, "--snakefile", "limits.smk", "--retries", "0",
                           "--set-resources", "solve_variant:mem_mb=60", log=log,
                           targets=["results/maps/gtr.csv", "results/over_time.txt"])
    yield {"wd": wd, "proc": proc, "log": log}
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=60)


@pytest.fixture(scope="module")
def slurm_run(cluster, limits_run, tmp_path_factory):
    """The tiny config on Slurm: a first run in which one solve_variant job is killed with
    scancel mid-run, then the same command again, as a user would after the failure."""
    wd = make_workdir(tmp_path_factory.mktemp("slurm-run"))
    first_log, second_log = wd / "first.log", wd / "second.log"
    # No retries: the killed job must be reported failed, not resubmitted within the run.
    t0 = time.time()
    proc = slurm_snakemake(wd, "--retries", "0", *OVERRIDES, log=first_log)
    killed = None
    deadline = time.time() + 300
    while killed is None and proc.poll() is None and time.time() < deadline:
        found = running_job("rule_solve_variant_wildcards_", wd)
        if found:
            time.sleep(2)  # well inside the job (about 10 s): its Snakemake has started
            run("scancel", found[0])
            killed = found
        time.sleep(0.2)
    first_rc = finish(proc)
    first_s = time.time() - t0
    snapshot = result_files(wd)
    t0 = time.time()
    second_rc = finish(slurm_snakemake(wd, *OVERRIDES, log=second_log))
    return {"wd": wd, "killed": killed, "first_rc": first_rc, "first": first_log.read_text(),
            "after_first": snapshot, "second_rc": second_rc, "second": second_log.read_text(),
            "seconds": (first_s, time.time() - t0)}


def test_tiny_run_on_slurm_is_byte_identical_to_local(slurm_run, tiny_run):
    assert slurm_run["second_rc"] == 0, slurm_run["second"][-5000:]
    slurm, local = result_files(slurm_run["wd"]), result_files(tiny_run)
    assert sorted(slurm) == sorted(local)
    assert [name for name in local if slurm[name] != local[name]] == []
    print(f"tiny config on Slurm: {slurm_run['seconds'][0]:.0f} s (first run, one job "
          f"cancelled) + {slurm_run['seconds'][1]:.0f} s (rerun)")


def test_cancelled_job_is_reported_failed_and_rerun_next_time(slurm_run, tiny_run):
    assert slurm_run["killed"], "no solve_variant job was seen running\n" + slurm_run["first"]
    jobid, comment = slurm_run["killed"]
    variant = comment.removeprefix("rule_solve_variant_wildcards_")
    first = slurm_run["first"]
    assert slurm_run["first_rc"] != 0, first[-5000:]
    assert f"SLURM-job '{jobid}' failed, SLURM status is: 'CANCELLED'" in first
    # Nothing half-written survives: the killed job's outputs are gone and every result that
    # exists after the failed run is the finished, local one byte for byte.
    after, local = slurm_run["after_first"], result_files(tiny_run)
    for out in (f"results/maps/{variant}.csv", f"results/lines/{variant}.json",
                f"results/tables/regions_{variant}.csv"):
        assert out not in after, out
    assert [name for name in after if after[name] != local.get(name)] == []
    # The next invocation reruns that job, and only the jobs the failure had held back.
    again = {j["wildcards"] for j in job_blocks(slurm_run["second"]).values()
             if j["rule"] == "solve_variant"}
    assert again == {f"variant={variant}"}


def test_every_rules_resources_reach_sbatch(slurm_run):
    """Slurm's record of each job (scontrol) against the threads, mem_mb and runtime that
    Snakemake resolved for it: every rule of the run, both invocations."""
    seen, cluster_rules = set(), set()
    for log in (slurm_run["first"], slurm_run["second"]):
        jobs = job_blocks(log)
        cluster_rules |= {j["rule"] for j in jobs.values() if not j["local"]}
        for sm_id, slurm_id in submissions(log).items():
            job, rec = jobs[sm_id], scontrol(slurm_id)
            assert not job["local"], job
            assert rec["Comment"].startswith(f"rule_{job['rule']}"), (job, rec["Comment"])
            assert rec["CPUs/Task"] == str(job["threads"]), (job, rec["CPUs/Task"])
            assert rec["MinMemoryNode"] == f"{job['resources']['mem_mb']}M", job
            minutes = int(job["resources"]["runtime"])
            assert rec["TimeLimit"] == f"{minutes // 60:02d}:{minutes % 60:02d}:00", job
            seen.add((job["rule"], job["threads"], job["resources"]["mem_mb"], minutes))
    # Every rule that ran off the main process went through sbatch, each with its own values.
    assert {s[0] for s in seen} == cluster_rules
    assert {"solve_variant", "validation_table"} <= cluster_rules
    assert ("validation_table", 2, "1500", 10) in seen  # the OVERRIDES arrived
    assert ("solve_variant", 1, "1000", 15) in seen  # as the rule declares it
    # The manifest is a localrule: it runs in the main process, never through sbatch.
    assert "localrule manifest:" in slurm_run["second"] + slurm_run["first"]
    sbatch = re.search(r"^sbatch call: (sbatch .*)$", slurm_run["second"], re.M)
    print("one job's sbatch line:", sbatch.group(1) if sbatch else None)


LIMITS_SNAKEFILE = """\
include: "Snakefile"


rule over_time:
    # A job that needs more than its runtime: Slurm's 1-minute minimum is the shortest limit.
    output:
        "results/over_time.txt",
    resources:
        runtime=1,
        mem_mb=1000,
    shell:
        "sleep 600 && touch {output}"
"""


def test_jobs_over_their_time_or_memory_fail_with_slurms_reason(limits_run):
    """solve_variant with too little memory (the real job, killed by Slurm's memory check) and a
    job that outlives its runtime: both fail, and the Snakemake log says why, in Slurm's words."""
    wd, log = limits_run["wd"], limits_run["log"]
    rc = finish(limits_run["proc"], timeout=400)
    text = log.read_text()
    assert rc != 0, text[-5000:]
    # Time: Slurm's state and its own message, both printed by Snakemake.
    assert re.search(r"SLURM-job '\d+' failed, SLURM status is: 'TIMEOUT'", text), text[-5000:]
    assert re.search(r"\*\*\* JOB \d+ ON \S+ CANCELLED AT \S+ DUE TO TIME LIMIT \*\*\*", text)
    # Memory: without cgroups Slurm's state is FAILED; its reason is in the Slurm log that
    # Snakemake names. (Snakemake 9.27 prints a failed job's logs only up to the first missing
    # one, and the killed solve_variant never wrote its own log, so the Slurm log is named, not
    # printed.)
    failed = re.search(r"SLURM-job '(\d+)' failed, SLURM status is: 'FAILED'.*\n(?:    .*\n)*?"
                       r"    log: results/logs/solve_variant/gtr.log, (\S+\.log)", text)
    assert failed, text[-5000:]
    slurm_log = Path(failed.group(2)).read_text()
    # Slurm's reason, from the memory check that killed it. (The later summary line "Exceeded
    # job memory limit" is not asserted: slurmstepd does not always write it, seen once in four
    # runs, with the kill line present.)
    assert re.search(r"exceeded memory limit \(\d+ > 62914560\), being killed", slurm_log)
    assert not (wd / "results/maps/gtr.csv").exists()
    assert not (wd / "results/over_time.txt").exists()
