#pragma once
// `ccsim sweep` and `ccsim sweep-merge` (app/cmd_sweep.cpp; docs/campaigns.md).
int cmdSweep(int argc, char** argv);
int cmdSweepMerge(int argc, char** argv);
