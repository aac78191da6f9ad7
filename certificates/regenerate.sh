#!/bin/sh
# Re-create the certificate bundles of specs/*.rimmp in certificates/<name>/
# (run from the repository root).  Bundles are reproducible: the signed files
# hold no wall-clock time; timings.json is unsigned and not committed.
# rimmp-check exits 1 for tug (unrealizable, certified by a counter-strategy):
# that is the expected answer, not an error.
set -u
for spec in specs/*.rimmp; do
  name=$(basename "$spec" .rimmp)
  rimmp-check "$spec" --out "certificates/$name" --jobs 1 --quiet > /dev/null
  echo "$name: rimmp-check exit $?"
  rimmp-check audit "certificates/$name" --quiet || exit 1
done
