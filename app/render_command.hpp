#pragma once
// `ccsim render RUN_DIR`: re-films a run from its log.h5 (app/cmd_render.cpp).
int cmdRender(int argc, char** argv);
// `ccsim montage RUN_A RUN_B ...`: several runs in one film and one figure (app/cmd_render.cpp).
int cmdMontage(int argc, char** argv);
