#!/usr/bin/env bash
# Mutation score of src/: tests/mutation/run.sh [--seed S] [--count N]
# [--seconds T] [--file F]... [--min P] [--list]. The mutants are built in a
# copy of the tree (build-mutation/ by default), so src/ is never modified.
# Ends with "mutants: K killed of N (P%)". See tests/mutation/README.md.
set -euo pipefail
exec python3 "$(dirname "$0")/mutate.py" "$@"
