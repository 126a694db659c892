// tests/fit/test_csv_pipeline.cpp: read_csv_records on files large enough (over 4 MiB) to be
// tokenised on a second thread: every record reaches the sink once, in file order, with the
// line it starts on; errors come after the records before them and name the same line as in a
// small file; a sink that stops or throws ends the reading (no hang, no record after it).
// The expected records and lines are those the writer below puts in the file, counted as it
// writes (blank lines, quoted cells spanning lines), not what the reader reports.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "fit_test_util.hpp"
#include "wallpush/fit/csv_reader.hpp"

namespace wallpush::fit {
namespace {

using test::TempDir;

/// A CSV of `rows` data rows of 3 cells (about 60 bytes each), with a blank line every 997 rows
/// and, every 1999 rows, a quoted cell holding a line break. `lines` receives the line each
/// record starts on (header first), `first_cells` each record's first cell.
std::string big_csv(int rows, std::vector<int>* lines, std::vector<std::string>* first_cells) {
  std::string s = "a,b,c\n";
  int line = 1;
  lines->push_back(line++);
  first_cells->push_back("a");
  for (int r = 0; r < rows; ++r) {
    if (r % 997 == 0) {
      s += "\n";
      ++line;
    }
    const std::string first = std::to_string(r);
    lines->push_back(line);
    first_cells->push_back(first);
    s += first + "," + std::to_string(std::sin(r) * 1e3) + ",";
    if (r % 1999 == 0) {
      s += "\"two\nlines\"\n";
      line += 2;
    } else {
      s += "0.12345678901234567890123\n";
      ++line;
    }
  }
  return s;
}

constexpr int kRows = 100000;  // about 5.5 MB: above the 4 MiB at which the second thread reads

TEST(CsvPipeline, EveryRecordInOrderWithItsLine) {
  TempDir dir;
  std::vector<int> lines;
  std::vector<std::string> first;
  const std::string text = big_csv(kRows, &lines, &first);
  ASSERT_GT(text.size(), std::size_t{4} << 20);
  const std::string path = dir.write("big.csv", text);
  std::vector<int> got_lines;
  std::size_t mismatches = 0, wrong_width = 0;
  read_csv_records(path, [&](std::span<const std::string_view> cells, int line) {
    const std::size_t i = got_lines.size();
    got_lines.push_back(line);
    if (cells.size() != 3) ++wrong_width;
    if (i >= first.size() || cells.empty() || cells[0] != first[i]) ++mismatches;
    return true;
  });
  EXPECT_EQ(got_lines, lines);
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(wrong_width, 0u);
}

TEST(CsvPipeline, TruncatedLastLineAfterAllCompleteRecords) {
  TempDir dir;
  std::vector<int> lines;
  std::vector<std::string> first;
  std::string text = big_csv(kRows, &lines, &first);
  text += "12,3.4,5";  // no line break: refused, after every complete record
  const std::string path = dir.write("cut.csv", text);
  std::size_t records = 0;
  const InputError e = test::expect_input_error([&] {
    read_csv_records(path, [&](std::span<const std::string_view>, int) {
      ++records;
      return true;
    });
  });
  EXPECT_EQ(records, lines.size());
  EXPECT_EQ(e.line(), lines.back() + 1);
  EXPECT_EQ(e.problem(), kTruncatedFileProblem);
}

TEST(CsvPipeline, SinkThatStopsEndsTheReading) {
  TempDir dir;
  std::vector<int> lines;
  std::vector<std::string> first;
  const std::string path = dir.write("big.csv", big_csv(kRows, &lines, &first));
  int calls = 0, last_line = 0;
  read_csv_records(path, [&](std::span<const std::string_view>, int line) {
    ++calls;
    last_line = line;
    return calls < 50000;
  });
  EXPECT_EQ(calls, 50000);
  EXPECT_EQ(last_line, lines[49999]);
}

TEST(CsvPipeline, SinkThatThrowsPropagates) {
  TempDir dir;
  std::vector<int> lines;
  std::vector<std::string> first;
  const std::string path = dir.write("big.csv", big_csv(kRows, &lines, &first));
  int calls = 0;
  EXPECT_THROW(read_csv_records(path,
                                [&](std::span<const std::string_view>, int) {
                                  if (++calls == 70000) throw std::runtime_error("sink");
                                  return true;
                                }),
               std::runtime_error);
  EXPECT_EQ(calls, 70000);
}

TEST(CsvPipeline, BadCellNamesItsLineAsInASmallFile) {
  TempDir dir;
  std::string big = "t,roll,pitch,contact_yaw,contact_pitch,thrust,torque_roll,torque_pitch,torque_yaw,force_normal,"
                    "force_lateral,force_vertical\n";
  std::string small = big;
  const std::string row = ",0.01,0.48,0.1,0.003,15.5,0.02,0.01,0.001,7.2,0.1,0.05\n";
  for (int k = 0; k < 90000; ++k) {
    const std::string r = std::to_string(k * 1e-3) + (k == 70000 ? ",x,0.48,0.1,0.003,15.5,0.02,0.01,0.001,7.2,0.1,0.05\n" : row);
    big += r;
    if (k < 100 || k == 70000) small += r;
  }
  ASSERT_GT(big.size(), std::size_t{4} << 20);
  const InputError eb = test::expect_input_error([&] { read_canonical_log(dir.write("big.csv", big)); });
  const InputError es = test::expect_input_error([&] { read_canonical_log(dir.write("small.csv", small)); });
  EXPECT_EQ(eb.line(), 70002);  // the header is line 1, row k on line k + 2
  EXPECT_EQ(eb.key(), "roll");
  EXPECT_EQ(es.line(), 102);
  EXPECT_EQ(eb.problem(), es.problem());
}

}  // namespace
}  // namespace wallpush::fit
