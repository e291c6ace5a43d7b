// The translation unit that builds tests/support/precompiled.hpp's
// precompiled header (tests/CMakeLists.txt, dc_test_pch).
