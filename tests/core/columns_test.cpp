// The output columns (kSampleColumns, vsa/core/sample.hpp): the CSV writes each column's own
// value under its own name, and the docs list every column.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "vsa/core/report.hpp"
#include "vsa/core/resources.hpp"
#include "vsa/core/sample.hpp"

namespace vsa {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

TEST(Columns, EveryColumnIsNamedOnceWithItsOwnMemberAndUnit) {
  std::set<std::string_view> names;
  const Sample sample;
  std::set<const double*> members;  // where each column's member lives in one Sample
  for (const SampleColumn& c : kSampleColumns) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name;
    EXPECT_TRUE(members.insert(&(sample.*(c.member))).second) << c.name << " shares a member";
    EXPECT_FALSE(c.unit.empty()) << c.name;
    EXPECT_FALSE(c.symbol.empty()) << c.name;
    EXPECT_FALSE(c.doc.empty()) << c.name;
  }
  EXPECT_EQ(members.size() * sizeof(double), sizeof(Sample)) << "a member of Sample has no column";
}

TEST(Columns, TheCsvWritesEachColumnsValueUnderItsName) {
  Sample s;
  double v = 1.0;
  for (const SampleColumn& c : kSampleColumns) s.*(c.member) = v++;  // every value distinct
  for (const bool closed : {false, true}) {
    std::ostringstream out;
    write_csv_header(out, closed, false);
    write_csv_rows(out, std::span<const Sample>(&s, 1), closed, "");
    std::istringstream in(out.str());
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    const std::vector<std::string> names = split(header), values = split(row);
    ASSERT_EQ(names.size(), values.size());
    std::size_t expected = 0;
    for (const SampleColumn& c : kSampleColumns) {
      expected += c.use == ColumnUse::kAlways || (closed && c.use == ColumnUse::kClosedLoop);
    }
    EXPECT_EQ(names.size(), expected) << header;
    for (std::size_t i = 0; i < names.size(); ++i) {
      EXPECT_EQ(std::stod(values[i]), column(s, names[i])) << names[i];
    }
  }
}

TEST(Columns, TheDocsColumnTableIsTheRegistry) {
  std::ifstream in(resource_dir() / ".." / "docs" / "scenarios.md");
  ASSERT_TRUE(in) << "docs/scenarios.md not found";
  std::stringstream docs;
  docs << in.rdbuf();
  EXPECT_NE(docs.str().find(columns_markdown()), std::string::npos)
      << "docs/scenarios.md's column table differs from kSampleColumns:\n"
      << columns_markdown();
}

}  // namespace
}  // namespace vsa
