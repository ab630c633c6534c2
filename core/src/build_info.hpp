#pragma once
// What CMake knew when it configured this build: core/src/build_info.cpp.in, generated into the
// build tree (only that one file is recompiled when the git revision changes).

namespace vsa::build_info {

// project(VERSION) of the top CMakeLists.txt, plus " (git <describe>)" from a checkout.
const char* version();
// The build tree, where a program that was not installed still lives.
const char* build_dir();

}  // namespace vsa::build_info
