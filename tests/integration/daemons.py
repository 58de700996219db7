"""Starts and stops the servers of the integration tests. Each one dies with the test that started it
(PR_SET_PDEATHSIG), also when CTest kills the test at its timeout; SIGTERM to the test raises an exception, so
that its clean-up runs."""
import ctypes
import signal
import subprocess

PR_SET_PDEATHSIG = 1
_libc = ctypes.CDLL(None, use_errno=True)


def _die_with_parent():
    _libc.prctl(PR_SET_PDEATHSIG, signal.SIGTERM)


def start(cmd, log_path, **kwargs):
    """cmd in the foreground of a child process, its standard output and error in log_path."""
    with open(log_path, "w") as log:
        return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, preexec_fn=_die_with_parent, **kwargs)


def stop(process, timeout=15):
    process.terminate()
    try:
        process.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()


def raise_on_sigterm(exception_type):
    def handler(signum, _frame):
        raise exception_type("terminated by signal %d" % signum)
    signal.signal(signal.SIGTERM, handler)
