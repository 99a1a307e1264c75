#!/usr/bin/env python3
"""End-to-end tests of the firmware in QEMU (hal/firmware/qemu, docs/firmware.md).

The QEMU image (netduinoplus2, STM32F405) runs the device core with the crane simulated on
the chip; its USART2 is a pseudo-terminal (-serial pty), its USART1 the firmware's own log
(-serial file:LOG). `cranelab run --backend serial:PTY` drives it.

  ismc        cranelab run --controller ismc --xd 0.3 --thetad 135 --duration 15 reaches
              the target within 5 mm and 0.5 deg (its summary line and its recording's last
              row), exit status 0.
  watchdog    the host is killed (SIGKILL) in the middle of a move: the firmware's log shows
              the watchdog zeroing the PWM not before 50 ms after the last command it
              applied, at its first check from 50 ms on (50-51 ms; up to 55 ms allowed for
              QEMU's scheduling on a loaded host), with pwm=0,0, and the status lines after it show PWM zero and the
              crane coming to rest.
  reconnect   after that, a second `cranelab run` (the same command as ismc; a new host: its
              commands start at 0 again) links, the firmware applies its first command and
              the following ones with none ignored as a repeat, no device fault stops it, and
              the run reaches the target as in ismc.

usage: qemu_e2e.py TEST --qemu QEMU --elf ELF --cranelab CRANELAB [--keep DIR]
"""
import argparse
import fcntl
import os
import re
import select
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import termios
import threading
import time
import tty

TARGET_X_M = 0.3
TARGET_THETA_DEG = 135.0
TOL_X_M = 0.005
TOL_THETA_DEG = 0.5
# This VM stalls a process for up to ~115 ms at times (README, "Benchmarks"); the host's
# default 20 ms sensor timeout then ends a run that has nothing wrong with it. As in
# tests/e2e/serial_e2e_test.sh, the host tolerates 250 ms; the firmware's own watchdog
# stays at the protocol's 50 ms of its wall time (that is what the watchdog test checks).
HOST_SENSOR_TIMEOUT_MS = "250"


RIG_RT_PRIORITY = 10    # QEMU and this script's relay: SCHED_RR, when allowed (root)
HOST_RT_PRIORITY = "20"  # the host's loop and port thread (cranelab run --priority)


def raise_priority():
    """QEMU's STM32 USART holds one received byte: every byte of the host's 15 per ms costs
    QEMU's I/O thread a wake-up, about 50-70 us on this 2-core VM. The rig (QEMU, the relay)
    runs real-time round-robin when allowed (root): a build beside the test (normal
    priority) then cannot hold it back for the 50 ms that trip the firmware's watchdog,
    which a nice level alone did not prevent (CI, 2026-12-16: a watchdog expiry mid-run
    while a build ran). QEMU's guest sleeps between its ticks (WFI), so the rig does not
    take a core for itself; the kernel's RT throttling keeps 5 % for the rest anyway.
    Without the permission: nice -10, else nothing."""
    try:
        os.sched_setscheduler(0, os.SCHED_RR, os.sched_param(RIG_RT_PRIORITY))
        return
    except (OSError, AttributeError):
        pass
    try:
        os.nice(-10)
    except OSError:
        pass


class Qemu:
    """QEMU with the firmware; `pty` is the port the host opens.

    direct: QEMU's own pty (-serial pty) is the host's port. QEMU 7.2's STM32 USART takes one
    received byte at a time, 8-15 kB/s on this VM while the firmware streams, less than the
    host's 15 kB/s (docs/firmware.md, "The link's limit in QEMU 7.2"): the host's commands
    queue up in the pty, arrive ever later, and the host's write fails once it is full.

    relay (the default): QEMU's USART2 is a Unix socket; this script gives the host a pty of
    its own and relays. Device -> host: every byte. Host -> device: Hello and heartbeat
    frames always, and of the commands only the newest one that QEMU has not yet taken:
    a command arriving while QEMU is still reading the previous frames replaces the one
    still waiting here, as a lossy link would lose it (the firmware counts the gap; the
    protocol has no retransmission, a lost command is superseded by the next). The
    replaced commands are counted and printed. The firmware, the protocol bytes, the host
    and its serial backend on a pty are the real ones; only the UART's capacity is QEMU's.
    """

    def __init__(self, qemu, elf, work, direct=False):
        self.direct = direct
        self.log_path = os.path.join(work, "firmware.log")
        self.err_path = os.path.join(work, "qemu.err")
        self.sock_path = os.path.join(work, "usart2.sock")
        link = ["-serial", "pty"] if direct else [
            "-chardev", "socket,id=usart2,path=%s,server=on,wait=off" % self.sock_path,
            "-serial", "chardev:usart2"]
        with open(self.err_path, "w") as err:
            self.proc = subprocess.Popen(
                [qemu, "-M", "netduinoplus2", "-nodefaults", "-display", "none", "-monitor",
                 "none", "-serial", "file:" + self.log_path] + link + ["-kernel", elf],
                stdout=err, stderr=err, stdin=subprocess.DEVNULL, preexec_fn=raise_priority)
        self.connected = False  # a host has the port open
        self.stopping = False
        self.commands_replaced = 0
        self.commands_forwarded = 0
        if direct:
            self._open_qemu_pty()
        else:
            self._open_relay()
        self.worker.start()
        self.wait_log(r"event=boot", 10)
        time.sleep(1.5)

    # ---- direct: QEMU's pty -------------------------------------------------------------
    def _open_qemu_pty(self):
        self.pty = None
        deadline = time.time() + 10
        while time.time() < deadline and self.pty is None:
            m = re.search(r"redirected to (/dev/pts/\d+) \(label serial1\)", open(self.err_path).read())
            if m:
                self.pty = m.group(1)
            elif self.proc.poll() is not None:
                break
            time.sleep(0.05)
        if self.pty is None:
            raise RuntimeError("QEMU did not start: " + open(self.err_path).read())
        # QEMU notices a client on its pty by polling once a second and drops what the guest
        # sends until then: hold the slave open for the whole test. While no host is
        # connected, read and drop what the firmware sends: QEMU's USART writes each byte with
        # a blocking write, so a full pty would stop the emulated CPU (its watchdog, its log).
        self.holder = os.open(self.pty, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
        self.worker = threading.Thread(target=self._drain, daemon=True)

    def _drain(self):
        while not self.stopping:
            if self.connected:
                time.sleep(0.005)
                continue
            ready, _, _ = select.select([self.holder], [], [], 0.005)
            if ready and not self.connected:
                try:
                    os.read(self.holder, 65536)
                except OSError:
                    pass

    # ---- relay: a pty for the host, a socket to QEMU ------------------------------------
    def _open_relay(self):
        deadline = time.time() + 10
        self.sock = None
        while time.time() < deadline and self.sock is None:
            try:
                s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
                s.connect(self.sock_path)
                self.sock = s
            except OSError:
                if self.proc.poll() is not None:
                    break
                time.sleep(0.05)
        if self.sock is None:
            raise RuntimeError("QEMU did not start: " + open(self.err_path).read())
        self.sock.setblocking(False)
        self.master, slave = os.openpty()
        tty.setraw(slave)
        self.pty = os.ttyname(slave)
        self.slave = slave  # held open: the master never sees a hang-up between two hosts
        os.set_blocking(self.master, False)
        self.worker = threading.Thread(target=self._relay, daemon=True)

    def _qemu_backlog(self):
        """Bytes (in kernel accounting) sent to QEMU that it has not read yet."""
        return struct.unpack("i", fcntl.ioctl(self.sock, termios.TIOCOUTQ, b"\0\0\0\0"))[0]

    def _relay(self):
        from_host = b""         # bytes of an unfinished frame
        pending = []            # whole frames waiting for QEMU, at most one command among them
        to_host = bytearray()
        while not self.stopping:
            want_write = [self.master] if to_host else []
            ready, writable, _ = select.select([self.master, self.sock], want_write, [], 0.0005)
            if self.master in ready:
                try:
                    data = os.read(self.master, 65536)
                except OSError:
                    data = b""
                frames = (from_host + data).split(b"\0")
                from_host = frames.pop()
                for f in frames:
                    if not f:
                        continue
                    frame = f + b"\0"
                    is_command = len(frame) == 15 and frame[1] == 0x11
                    if is_command:
                        kept = [p for p in pending if not (len(p) == 15 and p[1] == 0x11)]
                        self.commands_replaced += len(pending) - len(kept)
                        pending = kept
                    pending.append(frame)
            if self.sock in ready:
                try:
                    data = self.sock.recv(65536)
                except BlockingIOError:
                    data = b""
                if data and self.connected:
                    to_host += data
                    if len(to_host) > 1 << 20:  # a host that stopped reading: keep the newest
                        del to_host[:len(to_host) - (1 << 20)]
            if to_host and self.master in writable:
                try:
                    del to_host[:os.write(self.master, bytes(to_host))]
                except BlockingIOError:
                    pass
            if pending and self._qemu_backlog() == 0:
                out = b"".join(pending)
                self.commands_forwarded += sum(1 for p in pending if len(p) == 15 and p[1] == 0x11)
                pending = []
                try:
                    self.sock.sendall(out)
                except OSError:
                    pass

    # ---- both ---------------------------------------------------------------------------
    def host_connects(self):
        """Before a host opens the port: from now on it gets every byte."""
        if not self.direct:
            termios.tcflush(self.slave, termios.TCIFLUSH)  # nothing stale for the new host
        self.connected = True
        time.sleep(0.05)

    def host_gone(self):
        self.connected = False
        if not self.direct:
            print("relay: %d commands forwarded to QEMU, %d replaced by a newer one before "
                  "QEMU could take them" % (self.commands_forwarded, self.commands_replaced))

    def log(self):
        try:
            return open(self.log_path, errors="replace").read()
        except FileNotFoundError:
            return ""

    def wait_log(self, pattern, timeout_s, start=0):
        deadline = time.time() + timeout_s
        while time.time() < deadline:
            m = re.search(pattern, self.log()[start:])
            if m:
                return m
            time.sleep(0.05)
        raise RuntimeError("the firmware log never showed /%s/:\n%s" % (pattern, self.log()[-3000:]))

    def stop(self):
        self.connected = False
        self.proc.terminate()
        try:
            self.proc.wait(5)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.stopping = True
        self.worker.join()
        if self.direct:
            os.close(self.holder)
        else:
            self.sock.close()
            os.close(self.master)
            os.close(self.slave)


def host_args(cranelab, pty, duration, record):
    return [cranelab, "run", "--backend", "serial:" + pty, "--controller", "ismc", "--xd",
            str(TARGET_X_M), "--thetad", str(TARGET_THETA_DEG), "--duration", str(duration),
            "--sensor-timeout-ms", HOST_SENSOR_TIMEOUT_MS, "--record", record,
            "--priority", HOST_RT_PRIORITY]


def last_row(csv_path):
    """The last row of the recording's numeric columns (t, x, theta, ...)."""
    with open(csv_path) as f:
        header = f.readline().strip().split(",")
        last = None
        for line in f:
            fields = line.strip().split(",")
            try:
                last = {k: float(v) for k, v in zip(header, fields) if k in ("t", "x", "theta")}
            except ValueError:
                continue
    return last


class Checks:
    def __init__(self):
        self.failed = 0

    def check(self, name, ok, detail=""):
        print(("ok: " if ok else "FAIL: ") + name + (" (" + detail + ")" if detail else ""))
        self.failed += 0 if ok else 1


def check_reaches_target(checks, label, out, rc, csv_path):
    print(out.rstrip())
    checks.check(label + ": run exits 0", rc == 0, "exit %d" % rc)
    m = re.search(r"final: x ([-0-9.]+) m .*theta ([-0-9.]+) deg", out)
    checks.check(label + ": summary line", m is not None)
    if m:
        x, theta = float(m.group(1)), float(m.group(2))
        checks.check(label + ": final x within 5 mm of 0.3 m", abs(x - TARGET_X_M) <= TOL_X_M,
                     "x %.4f m" % x)
        checks.check(label + ": final theta within 0.5 deg of 135 deg",
                     abs(theta - TARGET_THETA_DEG) <= TOL_THETA_DEG, "theta %.3f deg" % theta)
    row = last_row(csv_path) if os.path.exists(csv_path) else None
    checks.check(label + ": recording has rows", row is not None)
    if row:
        theta_deg = row["theta"] * 180.0 / 3.141592653589793
        checks.check(label + ": recording's last row within tolerance",
                     abs(row["x"] - TARGET_X_M) <= TOL_X_M and abs(theta_deg - TARGET_THETA_DEG) <= TOL_THETA_DEG,
                     "t %.3f s, x %.4f m, theta %.3f deg" % (row["t"], row["x"], theta_deg))
    m = re.search(r"link: (\d+) frames received, (\d+) lost, (\d+) repeated, (\d+) corrupted", out)
    if m:
        # A host that reconnects joins a stream in progress (the firmware keeps streaming to
        # the old host's link): the first bytes it reads can be the tail of a frame, one
        # framing error, after which the decoder is in step (docs/serial-protocol.md 8).
        allowed = 1 if label == "reconnect" else 0
        checks.check(label + ": no corrupted frame from the firmware%s" %
                     (" (but the partial first one of a stream joined mid-frame)" if allowed else ""),
                     int(m.group(4)) <= allowed,
                     "%s received, %s lost, %s corrupted" % (m.group(1), m.group(2), m.group(4)))


def run_host(args, timeout):
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=timeout)
    return p.returncode, p.stdout


def test_ismc(a, qemu, work, checks):
    csv = os.path.join(work, "ismc.csv")
    qemu.host_connects()
    rc, out = run_host(host_args(a.cranelab, qemu.pty, 15, csv), 60)
    qemu.host_gone()
    check_reaches_target(checks, "ismc", out, rc, csv)


REST_WITHIN_SIM_S = 10   # the jib, cut at full speed, coasts ~2 s; the trolley less
REST_COUNTS_PER_SIM_S = 50


class Status:
    """One `event=status` line of the firmware's log (hal/firmware/qemu/netduinoplus2.cpp)."""
    PATTERN = re.compile(r"fw t_us=(\d+) event=status .*tripped=(\d) .*sim_steps=(\d+) .*"
                         r"counts=(-?\d+),(-?\d+),.* pwm=(\d+),(\d+)")

    def __init__(self, m):
        self.t_us = int(m.group(1))
        self.tripped = m.group(2) == "1"
        self.sim_steps = int(m.group(3))   # 1 ms steps of the crane simulated on the chip
        self.counts = (int(m.group(4)), int(m.group(5)))
        self.pwm = (int(m.group(6)), int(m.group(7)))


def statuses_after(log, t_us):
    return [s for s in (Status(m) for m in Status.PATTERN.finditer(log)) if s.t_us > t_us]


def at_rest(a, b):
    """Less than REST_COUNTS_PER_SIM_S counts per simulated second on both axes from a to b."""
    sim_s = max(b.sim_steps - a.sim_steps, 1) / 1000.0
    return all(abs(b.counts[i] - a.counts[i]) < REST_COUNTS_PER_SIM_S * sim_s for i in (0, 1))


def wait_until_at_rest(qemu, start, expiry_us, wall_timeout_s=45):
    """The status lines after the expiry, until two in a row show the crane at rest or the
    simulated crane has run REST_WITHIN_SIM_S seconds past the expiry (or the wall timeout)."""
    deadline = time.time() + wall_timeout_s
    while True:
        late = statuses_after(qemu.log()[start:], expiry_us)
        if len(late) >= 2 and (at_rest(late[-2], late[-1]) or
                               late[-1].sim_steps - late[0].sim_steps >= REST_WITHIN_SIM_S * 1000):
            return late
        if time.time() > deadline:
            return late
        time.sleep(0.2)


def test_watchdog(a, qemu, work, checks, then_reconnect=False):  # noqa: C901 (one story)
    csv = os.path.join(work, "killed.csv")
    start = len(qemu.log())
    qemu.host_connects()
    host = subprocess.Popen(host_args(a.cranelab, qemu.pty, 30, csv), stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    qemu.wait_log(r"event=first_command", 10, start)
    time.sleep(2.0)  # in the middle of the move: the trolley and the jib are driven
    before_kill = len(qemu.log())
    alive = host.poll() is None
    checks.check("watchdog: the host was still running its move when killed", alive,
                 "" if alive else "it had ended by itself: " + host.stdout.read()[-400:])
    host.send_signal(signal.SIGKILL)
    host.wait()
    qemu.host_gone()
    m = qemu.wait_log(r"fw t_us=(\d+) event=watchdog_expired last_seq=(\d+) last_command_us=(\d+) "
                      r"gap_us=(\d+) previous_check_gap_us=(\d+) "
                      r"duty=(-?\d+),(-?\d+) pwm=(\d+),(\d+)", 5, before_kill)
    t_us, seq, last_us, gap_us, prev_gap_us = (int(m.group(i)) for i in (1, 2, 3, 4, 5))
    print(m.group(0))
    checks.check("watchdog: expired once the host was killed", True, "last command seq %d" % seq)
    # docs/serial-protocol.md 7.1: when 50 ms or more have passed, at the latest at the first
    # 1 ms tick after that. The firmware checks at every SysTick and every frame: it must
    # not trip before 50 ms, and must trip at its first check from 50 ms on (the check
    # before found less). That check is at 50-51 ms when QEMU runs the guest on time; a
    # loaded host can hold QEMU's CPU thread back by a few ms (the guest's clock is the
    # host's), allowed up to 55 ms: beyond that the test fails as a late watchdog.
    checks.check("watchdog: not before 50 ms after the last applied command (device clock)",
                 gap_us >= 50000, "gap %.3f ms" % (gap_us / 1000))
    checks.check("watchdog: tripped at its first check from 50 ms on",
                 prev_gap_us < 50000, "previous check at %.3f ms" % (prev_gap_us / 1000))
    checks.check("watchdog: PWM zeroed at most 51 ms (+ QEMU's scheduling, up to 55 ms) "
                 "after the last command", gap_us <= 55000,
                 "gap %.3f ms, checks %.3f ms apart" % (gap_us / 1000, (gap_us - prev_gap_us) / 1000))
    checks.check("watchdog: duty and PWM zero at the expiry",
                 all(m.group(i) == "0" for i in (6, 7, 8, 9)))
    # The status lines after it (one a device second): PWM stays zero and the undriven crane
    # brakes to rest. Waited for on the device's own clock and the simulated crane's steps,
    # not the host's: a loaded host runs QEMU, and the crane simulated on the chip, slower
    # than the wall clock (the CI machine ran ~570 simulated ms per device second).
    late = wait_until_at_rest(qemu, before_kill, t_us)
    checks.check("watchdog: status lines after the expiry", len(late) >= 2, "%d lines" % len(late))
    if len(late) >= 2:
        checks.check("watchdog: still tripped, PWM zero",
                     all(s.tripped and s.pwm == (0, 0) for s in late))
        # Undriven, the axes brake to rest (back-EMF, friction); the swinging payload may
        # still nudge them by a few counts. A driven axis moved thousands of counts a
        # second during the move; it coasts for a while after the PWM is cut.
        a1, b1 = late[-2], late[-1]
        checks.check("watchdog: the trolley and the jib come to rest (< 50 counts in a simulated "
                     "second) within %d simulated seconds of the expiry" % REST_WITHIN_SIM_S,
                     at_rest(a1, b1),
                     "counts x %d -> %d, theta %d -> %d over %d simulated ms"
                     % (a1.counts[0], b1.counts[0], a1.counts[1], b1.counts[1],
                        b1.sim_steps - a1.sim_steps))
    if not then_reconnect:
        return
    # A new host: it sends a Hello, and its commands start at 0 again (issue 12, item 1: a
    # device that kept the old host's last sequence would ignore them all as repeats).
    hello_at = len(qemu.log())
    csv2 = os.path.join(work, "reconnect.csv")
    qemu.host_connects()
    rc, out = run_host(host_args(a.cranelab, qemu.pty, 15, csv2), 60)
    qemu.host_gone()
    log = qemu.log()[hello_at:]
    checks.check("reconnect: the new host linked", "connected: device 'cranelab-fw" in out)
    checks.check("reconnect: the firmware saw its Hello", "event=hello version=1 linked=1" in log)
    # The new host numbers from 0 again, far behind the killed host's last sequence: a
    # device that kept that sequence would take them all for repeats. (The relay may have
    # replaced command 0 itself by command 1 before QEMU took it.)
    m = re.search(r"event=first_command seq=(\d+)", log)
    checks.check("reconnect: its first command, far behind the old host's last sequence %d, "
                 "is applied" % seq, m is not None and int(m.group(1)) < min(100, seq),
                 "seq %s" % (m.group(1) if m else "-"))
    before = re.findall(r"event=status .*applied=(\d+) repeated=(\d+)", qemu.log()[:hello_at])
    after = re.findall(r"event=status .*applied=(\d+) repeated=(\d+)", log)
    if before and after:
        applied = int(after[-1][0]) - int(before[-1][0])
        repeated = int(after[-1][1]) - int(before[-1][1])
        checks.check("reconnect: the new host's commands are applied, none ignored as a repeat",
                     applied >= 1000 and repeated == 0,
                     "%d applied, %d repeated" % (applied, repeated))
    else:
        checks.check("reconnect: status lines before and after", False)
    checks.check("reconnect: no device fault stopped the run (CommandBeforeHandshake, "
                 "WatchdogExpired)", "device fault" not in out)
    moved = max_motion(csv2) if os.path.exists(csv2) else None
    checks.check("reconnect: the new host's duties move the crane (x by > 5 mm or theta by > 1 deg)",
                 moved is not None and (moved[0] > 0.005 or moved[1] > 1.0),
                 "moved x %.4f m, theta %.3f deg" % moved if moved else "no recording")
    check_reaches_target(checks, "reconnect", out, rc, csv2)


def max_motion(csv_path):
    """The largest |x - x(0)| (m) and |theta - theta(0)| (deg) of a recording."""
    first, dx, dtheta = None, 0.0, 0.0
    with open(csv_path) as f:
        header = f.readline().strip().split(",")
        ix, it = header.index("x"), header.index("theta")
        for line in f:
            fields = line.strip().split(",")
            try:
                x, theta = float(fields[ix]), float(fields[it]) * 180.0 / 3.141592653589793
            except (ValueError, IndexError):
                continue
            if first is None:
                first = (x, theta)
            dx, dtheta = max(dx, abs(x - first[0])), max(dtheta, abs(theta - first[1]))
    return (dx, dtheta) if first else None


def main():
    raise_priority()  # the relay's threads, started later, inherit it
    p = argparse.ArgumentParser()
    p.add_argument("test", choices=["ismc", "watchdog", "reconnect"])
    p.add_argument("--qemu", required=True)
    p.add_argument("--elf", required=True)
    p.add_argument("--cranelab", required=True)
    p.add_argument("--keep", help="keep the logs in this directory")
    p.add_argument("--direct", action="store_true",
                   help="the host opens QEMU's own pty (no relay; see Qemu's docstring)")
    a = p.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="cranelab-fw-")
    os.makedirs(work, exist_ok=True)
    checks = Checks()
    qemu = Qemu(a.qemu, a.elf, work, direct=a.direct)
    try:
        if a.test == "ismc":
            test_ismc(a, qemu, work, checks)
        else:
            test_watchdog(a, qemu, work, checks, then_reconnect=a.test == "reconnect")
    except Exception as e:  # a step that could not happen is a failure, with its reason
        checks.check("test ran to the end", False, str(e))
    finally:
        qemu.stop()
        print("--- firmware log (last lines) ---")
        print("\n".join(qemu.log().splitlines()[-12:]))
    if checks.failed or a.keep:
        print("%s: %d check(s) failed; logs in %s" % (a.test, checks.failed, work))
    else:
        shutil.rmtree(work, ignore_errors=True)
        print("%s: all checks passed" % a.test)
    return 1 if checks.failed else 0


if __name__ == "__main__":
    sys.exit(main())
