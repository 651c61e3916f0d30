#!/bin/sh
# A log reader that dies as libhdf5 did on a crafted file (log_fuzz: SIGSEGV inside H5Dread): the process reading
# the log must report it, not die with it.
kill -SEGV $$
