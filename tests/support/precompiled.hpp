// The heavy headers most test programs include, precompiled once for all of
// them (tests/CMakeLists.txt, dc_test_pch). Only headers from outside the
// project: a change to ours must not rebuild every test.
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <ginac/ginac.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
