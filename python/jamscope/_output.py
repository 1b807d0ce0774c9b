"""Output files that never harm: written whole or not at all.

The same rules as the command line's -o: a new file is written beside its
final name and renamed into place when complete; a symbolic link is written
through (its target replaced, the link kept); a device or a pipe is written
directly; /dev/stdout and /dev/fd/N write to this process's descriptor, as
a shell's redirection would.  An exception (KeyboardInterrupt included)
leaves no partial file behind.
"""

import contextlib
import errno
import os
import re
import stat
import tempfile

_FD_LINK = re.compile(r"^/(?:proc/(self|\d+)/fd|dev/fd)/(\d+)$")
_MAX_LINKS = 40


def _fail(err, path, what):
    return OSError(err, f"{path}: {what}: {os.strerror(err)}", path)


def _resolve(path):
    """('fd', N) for a descriptor of ours, ('append', p) for another
    process's, or ('file', p): the final target, links followed."""
    p = os.path.abspath(path)
    for _ in range(_MAX_LINKS):
        m = _FD_LINK.match(p)
        if m:
            pid = m.group(1)
            if pid is None or pid == "self" or int(pid) == os.getpid():
                return "fd", int(m.group(2))
            return "append", p
        try:
            target = os.readlink(p)
        except FileNotFoundError:
            break
        except OSError as e:
            if e.errno == errno.EINVAL:  # not a link
                break
            raise _fail(e.errno, path, "cannot follow the link")
        p = os.path.normpath(os.path.join(os.path.dirname(p), target))
    else:
        raise OSError(errno.ELOOP, f"{path}: too many symbolic links", path)
    parent = os.path.realpath(os.path.dirname(p))
    return "file", os.path.join(parent, os.path.basename(p))


def _direct(path, opener):
    """Yields the descriptor `opener` gives, written in place (no rename),
    closed afterwards."""
    try:
        fd = opener()
    except OSError as e:
        raise _fail(e.errno, path, "cannot open") from None
    try:
        yield fd
    finally:
        os.close(fd)


@contextlib.contextmanager
def output_file(path):
    """Yields a descriptor to write `path` through; on success the file is
    in place, on an exception nothing is."""
    path = os.fspath(path)
    if not path:
        raise ValueError("path: the file name is empty")
    kind, where = _resolve(path)
    if kind == "fd":
        yield from _direct(path, lambda: os.dup(where))
        return
    if kind == "append":
        yield from _direct(path, lambda: os.open(where, os.O_WRONLY | os.O_APPEND))
        return
    try:
        st = os.stat(where)
    except FileNotFoundError:
        st = None
    except OSError as e:
        raise _fail(e.errno, path, "cannot write here") from None
    if st is not None and stat.S_ISDIR(st.st_mode):
        raise IsADirectoryError(errno.EISDIR, f"{path}: is a folder, not a file", path)
    if st is not None and not stat.S_ISREG(st.st_mode):
        # A device or a pipe: written as it is, never replaced.
        yield from _direct(path, lambda: os.open(where, os.O_WRONLY))
        return
    folder, name = os.path.split(where)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".tmp", dir=folder)
    except OSError as e:
        raise _fail(e.errno, path, "cannot create a file here") from None
    try:
        if st is not None:
            mode = stat.S_IMODE(st.st_mode)
        else:
            umask = os.umask(0)
            os.umask(umask)
            mode = 0o666 & ~umask
        os.fchmod(fd, mode)
        yield fd
        os.fsync(fd)
        os.close(fd)
        fd = -1
        os.replace(tmp, where)
    except BaseException:
        if fd >= 0:
            os.close(fd)
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
