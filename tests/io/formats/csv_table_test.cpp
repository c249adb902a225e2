#include "platoon/io/formats/csv_table.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "temp_dir.hpp"

namespace {

using platoon::CsvTable;

std::string errorOf(const std::string& path, const std::vector<std::string>& required, const std::string& column,
                    int what) {
  try {
    const CsvTable t(path, required);
    for (const auto& r : t.rows()) {
      if (what == 0) r.number(column);
      if (what == 1) r.integer(column);
      if (what == 2) r.text(column);
    }
  } catch (const platoon::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, ReadsCellsByColumnNameSkippingBlankLines) {
  const platoon::test::TempDir dir("csv");
  const std::string path = (dir / "t.csv").string();
  std::ofstream(path) << " b , a ,c\r\n1.5, x ,7\r\n\n  \n-2e-3,y,0\n";
  const CsvTable t(path, {"a", "b"});
  ASSERT_EQ(t.rows().size(), 2u);
  EXPECT_EQ(t.rows()[0].text("a"), "x");
  EXPECT_DOUBLE_EQ(t.rows()[0].number("b"), 1.5);
  EXPECT_EQ(t.rows()[0].integer("c"), 7u);
  EXPECT_EQ(t.rows()[1].line(), 5u);
  EXPECT_DOUBLE_EQ(t.rows()[1].number("b"), -0.002);
  EXPECT_TRUE(t.rows()[1].has("c"));
  EXPECT_FALSE(t.rows()[1].has("d"));
}

TEST(CsvTable, ErrorsAreOneLineNamingFileLineAndColumn) {
  const platoon::test::TempDir dir("csv");
  const std::string path = (dir / "t.csv").string();
  std::ofstream(path) << "n,k\n1,2\n2,x\n";
  EXPECT_EQ(errorOf(path, {}, "k", 0), path + ": line 3, k: not a number: 'x'");
  std::ofstream(path) << "n,k\n1,-2\n";
  EXPECT_EQ(errorOf(path, {}, "k", 1), path + ": line 2, k: not a non-negative integer: '-2'");
  std::ofstream(path) << "n,k\n1,2.5\n";
  EXPECT_EQ(errorOf(path, {}, "k", 1), path + ": line 2, k: not a non-negative integer: '2.5'");
  std::ofstream(path) << "n,k\n1\n";
  EXPECT_EQ(errorOf(path, {}, "k", 2), path + ": line 2, k: missing value");
  std::ofstream(path) << "n,k\n1,inf\n";
  EXPECT_EQ(errorOf(path, {}, "k", 0), path + ": line 2, k: not a number: 'inf'");
  EXPECT_EQ(errorOf(path, {"n", "t"}, "n", 0), path + ": t: column missing from the header");
  std::ofstream(path) << "";
  EXPECT_EQ(errorOf(path, {}, "n", 0), path + ": empty file (a header row is needed)");
  EXPECT_EQ(errorOf((dir / "none.csv").string(), {}, "n", 0), (dir / "none.csv").string() + ": cannot open");
}

}  // namespace

TEST(CsvTable, RowsByAFrameColumnAreInOrderAndUnique) {
  const platoon::test::TempDir dir("csv");
  const std::string path = (dir / "t.csv").string();
  std::ofstream(path) << "frame,v\n2,b\n0,a\n10,c\n";
  {
    const CsvTable t(path);
    const auto by = t.rowsBy("frame");
    ASSERT_EQ(by.size(), 3u);
    EXPECT_EQ(by.begin()->first, 0u);
    EXPECT_EQ(by.begin()->second->text("v"), "a");
    EXPECT_EQ(by.rbegin()->first, 10u);
    EXPECT_EQ(by.rbegin()->second->line(), 4u);
  }
  std::ofstream(path) << "frame,v\n2,b\n0,a\n02,c\n";
  try {
    CsvTable(path).rowsBy("frame");
    ADD_FAILURE() << "a duplicate frame was accepted";
  } catch (const platoon::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": line 4, frame: duplicate 02 (first on line 2)");
  }
}
