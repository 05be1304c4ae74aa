#!/usr/bin/env python3
"""Makes a chapter's Gradescope autograder: a zip with setup.sh and run_autograder at its root.

Usage: make_zip.py --chapter NN --out FILE.zip   (make autograder CHAPTER=NN)

The zip holds, beside the two scripts, autograder.json (the chapter, the files a student
submits, the commit it was made from) and reference/: this tree, git's files without build
folders or outputs. The reference is the instructor's: it holds every chapter's solution,
so a starter copy, which has none, cannot make one. What Gradescope does with the zip, and
what the student submits: autograder.py's docstring and docs/grading.md.
"""
import argparse
import json
import pathlib
import subprocess
import sys
import zipfile

sys.dont_write_bytecode = True
HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE))
from make_starter import LEFT_OUT  # noqa: E402
import project_files  # noqa: E402
from autograder import chapter_files  # noqa: E402

STAMP = (1980, 1, 1, 0, 0, 0)  # every entry's date: the same tree makes the same zip


def made_from():
    """The commit this tree is at, and whether it has changes not committed."""
    try:
        return subprocess.run(["git", "-C", str(ROOT), "describe", "--always", "--dirty"], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "not a git checkout"


def add(archive, name, data, mode):
    entry = zipfile.ZipInfo(name, STAMP)
    entry.external_attr = (0o100000 | mode) << 16  # a regular file with its permission bits
    entry.compress_type = zipfile.ZIP_DEFLATED
    archive.writestr(entry, data)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--chapter", required=True, help="the chapter graded, e.g. 04")
    parser.add_argument("--out", required=True, help="the zip to write")
    args = parser.parse_args()
    chapter = args.chapter.zfill(2)
    missing = [p for p in LEFT_OUT if not (ROOT / p).exists()]
    if missing:
        sys.exit(f"make autograder: this is a starter copy (it has no {missing[0]}): an autograder holds the "
                 "reference, every chapter's solution; make it in the solution tree")
    folders = [d for d in (ROOT / "chapters").iterdir() if d.name.startswith(f"{chapter}_")]
    if len(chapter) != 2 or not chapter.isdigit() or not folders:
        sys.exit(f"make autograder: no chapter {args.chapter} (chapters: {' '.join(project_files.chapters(ROOT))})")
    files = chapter_files(ROOT, chapter)
    if not files:
        sys.exit(f"make autograder: chapter {chapter} has no solution regions, so nothing to submit")
    config = {"chapter": chapter, "title": folders[0].name[3:].replace("_", " "), "files": files,
              "made_from": made_from()}

    names = [n for n in project_files.project_files(ROOT) if "__pycache__" not in n.split("/")]
    out = pathlib.Path(args.out).resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".tmp")
    with zipfile.ZipFile(tmp, "w") as archive:
        for script in ("setup.sh", "run_autograder"):
            add(archive, script, (HERE / script).read_bytes(), 0o755)
        add(archive, "autograder.json", json.dumps(config, indent=2) + "\n", 0o644)
        for name in names:
            add(archive, f"reference/{name}", (ROOT / name).read_bytes(), (ROOT / name).stat().st_mode & 0o777)
    tmp.replace(out)
    print(f"autograder: {out} ({out.stat().st_size // 1024} kB): chapter {chapter} ({config['title']}), "
          f"the reference at {config['made_from']} ({len(names)} files)")
    print("autograder: upload it to a Gradescope programming assignment worth 100 points; the student submits "
          f"{len(files)} files (one by one, or in their tree):")
    for name in files:
        print(f"  {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
