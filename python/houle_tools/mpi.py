"""How the scripts start houle on several processes with Open MPI (docs/cluster.md): the
launcher option, the command-line prefix and the environment. Used by houle_tools.mpi_compare,
houle_tools.mpi_restart, houle_tools.validation.wave_flume and houle_tools.bench.mpi_scaling."""
import os


def add_mpiexec_option(parser):
    """--mpiexec: the launcher (the tests pass CMake's MPIEXEC_EXECUTABLE; default mpirun)."""
    parser.add_argument("--mpiexec", default="mpirun")


def mpirun(mpiexec, processes, bind_to_none=False):
    """The command-line prefix that starts a command on `processes` processes. --oversubscribe:
    more processes than cores is allowed (the tests run 3 processes on 2 cores). bind_to_none:
    Open MPI binds each process to one core by default, which would put all the OpenMP threads
    of a process on one core."""
    return [mpiexec, "--oversubscribe"] + (["--bind-to", "none"] if bind_to_none else []) + [
        "-np", str(processes)]


def allow_root(env):
    """`env` (a mapping, updated in place and returned) with the two variables without which
    Open MPI refuses to start as root, when this process runs as root (docs/cluster.md)."""
    if os.geteuid() == 0:
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    return env


def mpi_env(threads, **more):
    """This process's environment with OMP_NUM_THREADS = threads and `more`, allowed to run as
    root (allow_root)."""
    return allow_root(dict(os.environ, OMP_NUM_THREADS=str(threads), **more))
