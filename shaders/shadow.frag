#version 330 core
// Depth is written by the fixed function; no colour attachment.
void main() {}
