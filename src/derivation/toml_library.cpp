// toml++'s compiled part, built here once (cmake/Dependencies.cmake, dc_toml):
// every other file includes its declarations only (TOML_HEADER_ONLY=0).
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
