#pragma once
// The fields of one CSV line, shared by the readers of run CSVs, FRF files and imported logs.
#include <string>
#include <string_view>
#include <vector>

namespace vsa {

// A field in double quotes may hold commas ("" is a quote); a carriage return is dropped.
std::vector<std::string> split_csv(std::string_view line);

}  // namespace vsa
