#pragma once
// `ccsim render RUN_DIR`: re-films a run from its log.h5 (app/cmd_render.cpp).
int cmdRender(int argc, char** argv);
