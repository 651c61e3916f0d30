#pragma once
// Subcommands that live outside main.cpp. Each takes main's argc/argv (argv[1] is the command's name) and returns
// the process exit code.

// ccsim compare REF NEW [...]: two run directories within tolerances (docs/compare.md).
int cmdCompare(int argc, char** argv);
// ccsim imgdiff EXPECTED.png ACTUAL.png [...]: the image metric alone.
int cmdImgdiff(int argc, char** argv);
