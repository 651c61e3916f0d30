#!/bin/sh
# A log writer that reads its whole input (the run's socket on fd 0), reports nothing and exits 0 without writing
# the file: the run must not take that for a written log.
cat >/dev/null
exit 0
