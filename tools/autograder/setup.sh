#!/usr/bin/env bash
# Gradescope runs this once, as it builds the autograder's image (make autograder CHAPTER=NN
# put it at the zip's root): the Debian packages of the reference's tools/setup.sh, then the
# reference built and graded, and the starter copy built in the scratch tree that each
# submission reuses (tools/autograder/autograder.py setup). AUTOGRADER_ROOT moves /autograder.
set -euo pipefail
root="${AUTOGRADER_ROOT:-/autograder}"
bash "$root/source/reference/tools/setup.sh"
exec python3 "$root/source/reference/tools/autograder/autograder.py" setup --root "$root"
