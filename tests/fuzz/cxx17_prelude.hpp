#pragma once
// Force-included (-include) into every file of the fuzz build only (tests/fuzz/CMakeLists.txt, CCSIM_FUZZ=ON).
// Debian 12's clang (14, and 16) cannot compile scenario::Node (a std::vector<std::pair<std::string, Node>>)
// against GCC 12's libstdc++ in C++20 mode (its constexpr containers need the pair complete inside itself),
// so the fuzz build compiles the fuzzed code as C++17; this supplies the one C++20 library name it uses.
#if __cplusplus < 202002L
namespace std::numbers {
inline constexpr double pi = 3.141592653589793238462643383279502884;
}  // namespace std::numbers
#endif
