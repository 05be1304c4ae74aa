"""The files of the project, and writing a copy of them that an incremental build can reuse."""
import pathlib
import re
import subprocess

# What never belongs in a copy: build folders, outputs, downloaded meshes (as .gitignore).
SKIPPED_TOP = ("out", ".git", ".cache", "compile_commands.json")


def skipped(name):
    first = name.split("/")[0]
    return (first.startswith("build") or first in SKIPPED_TOP or name.startswith("assets/large/")
            or name.endswith(".tmp"))


def project_files(source):
    """The project's files, relative to `source`: git's (tracked, and new ones not ignored)
    in a git checkout, else every file but the skipped ones."""
    source = pathlib.Path(source)
    names = None
    if (source / ".git").exists():
        try:
            out = subprocess.run(["git", "-C", str(source), "ls-files", "-z", "--cached", "--others",
                                  "--exclude-standard"], capture_output=True, check=True).stdout
            names = set(n for n in out.decode().split("\0") if n)
        except (subprocess.CalledProcessError, FileNotFoundError):
            names = None
    if names is None:
        names = set(str(p.relative_to(source)) for p in source.rglob("*") if p.is_file())
    return sorted(n for n in names if not skipped(n) and (source / n).is_file())


def chapters(source):
    """The chapter numbers of the tree `source`, from its chapters/NN_name folders."""
    return sorted(d.name[:2] for d in (pathlib.Path(source) / "chapters").iterdir()
                  if d.is_dir() and re.match(r"\d\d_", d.name))


def write_if_changed(path, data):
    """Writes `data` into `path` only when its bytes change (so that an incremental build
    stays small), atomically. Returns whether it wrote."""
    path = pathlib.Path(path)
    if path.exists() and path.read_bytes() == data:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".copy-tmp")
    tmp.write_bytes(data)
    tmp.replace(path)
    return True


def read_tree(source, names):
    """{name: (bytes, mode)} of `names` under `source`."""
    source = pathlib.Path(source)
    return {n: ((source / n).read_bytes(), (source / n).stat().st_mode & 0o777) for n in names}


def sync_tree(dest, files):
    """Makes `dest` hold exactly `files` ({name: (bytes, mode)}): writes what changed,
    removes what is not in it. Returns the names written."""
    dest = pathlib.Path(dest)
    written = []
    for name, (data, mode) in files.items():
        if write_if_changed(dest / name, data):
            written.append(name)
        if (dest / name).stat().st_mode & 0o777 != mode:
            (dest / name).chmod(mode)
    if dest.is_dir():
        for path in sorted(dest.rglob("*"), reverse=True):
            name = str(path.relative_to(dest))
            if path.is_file() and name not in files:
                path.unlink()
            elif path.is_dir() and not any(path.iterdir()):
                path.rmdir()
    return written
