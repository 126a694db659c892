// wallpush/logs/csv_reader.cpp: libcsv-driven record reading with line numbers.
#include "wallpush/logs/csv_reader.hpp"

#include <csv.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "wallpush/error.hpp"
#include "wallpush/interrupt.hpp"
#include "wallpush/limits.hpp"

namespace wallpush::logs {

namespace {

/// State shared with libcsv's callbacks: the cells of the record being assembled.
struct RecordBuilder {
  std::string buffer;                      // cell contents, back to back
  std::vector<std::size_t> ends;           // end offset of each cell in buffer
  std::vector<std::string_view> views;
  int line = 0;                            // physical line being fed
  int record_line = 0;                     // line the current record started on
  std::size_t pending = 0;                 // bytes fed since the last record ended
  bool stop = false;
  const std::function<bool(std::span<const std::string_view>, int)>* sink = nullptr;

  void cell(const char* s, std::size_t n) {
    if (ends.empty()) record_line = line;
    if (n) buffer.append(s, n);
    ends.push_back(buffer.size());
  }
  void end_record() {
    if (stop) return clear();
    views.clear();
    std::size_t begin = 0;
    for (std::size_t e : ends) {
      views.emplace_back(buffer.data() + begin, e - begin);
      begin = e;
    }
    if (!(*sink)(views, record_line)) stop = true;
    clear();
  }
  void clear() {
    buffer.clear();
    ends.clear();
    pending = 0;
  }
};

void on_cell(void* s, std::size_t n, void* data) {
  static_cast<RecordBuilder*>(data)->cell(static_cast<const char*>(s), s ? n : 0);
}
void on_record_end(int, void* data) { static_cast<RecordBuilder*>(data)->end_record(); }

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

void read_csv_records(const std::string& path,
                      const std::function<bool(std::span<const std::string_view>, int)>& on_record) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) throw InputError(path, 0, "", std::string("cannot open the file: ") + std::strerror(errno));
  csv_parser p;
  if (csv_init(&p, CSV_APPEND_NULL) != 0) throw std::bad_alloc();
  struct ParserFree {
    csv_parser* p;
    ~ParserFree() { csv_free(p); }
  } guard{&p};
  RecordBuilder rb;
  rb.sink = &on_record;
  // Feed one physical line at a time so every record knows its line number; libcsv keeps
  // quoted fields that span lines intact across calls.
  // 64 KiB, not zero-filled: a 1 MiB zeroed buffer per file cost more than reading a small file
  // (70 % of the time of the fuzz targets, in memset and page faults).
  constexpr std::size_t kChunk = 1 << 16;
  const auto chunk = std::make_unique_for_overwrite<char[]>(kChunk);
  rb.line = 1;
  std::size_t got = 0;
  bool open_line = false;  // the last line read so far has content and no line end yet
  while (!rb.stop && (got = std::fread(chunk.get(), 1, kChunk, f.get())) > 0) {
    if (interrupt_requested().load(std::memory_order_relaxed)) throw Interrupted();  // nothing is kept
    const char* s = chunk.get();
    const char* end = s + got;
    while (s < end && !rb.stop) {
      const char* nl = static_cast<const char*>(std::memchr(s, '\n', static_cast<std::size_t>(end - s)));
      const char* stop = nl ? nl + 1 : end;
      const auto n = static_cast<std::size_t>(stop - s);
      // libcsv holds a record until it ends: bound it, so a file without line breaks (binary
      // data, a sparse file of zeros) is refused instead of filling the memory.
      rb.pending += n;
      if (rb.pending > kMaxCsvRecordBytes)
        throw InputError(path, rb.ends.empty() ? rb.line : rb.record_line, "",
                         "a record longer than " + bytes_text(kMaxCsvRecordBytes) +
                             " (the limit on one CSV row): not a CSV lab log");
      // libcsv grows a cell's buffer by blk_size bytes at a time (128 by default), a copy per
      // block: quadratic in the cell's length (a 16 MB cell took over ten minutes under ASan,
      // whose realloc always copies). Blocks as large as the record so far: geometric growth.
      csv_set_blk_size(&p, std::max(kChunk, rb.pending));
      if (csv_parse(&p, s, n, on_cell, on_record_end, &rb) != n)
        throw InputError(path, rb.line, "", std::string("not valid CSV: ") + csv_strerror(csv_error(&p)));
      if (nl) {
        open_line = false;
      } else {  // a piece of the file's last line so far (it may go on in the next chunk)
        const char* from = s;
        for (const char* c = stop; c > s; --c)
          if (c[-1] == '\r') {  // old Mac line ends
            from = c;
            open_line = false;
            break;
          }
        for (const char* c = from; c < stop && !open_line; ++c) open_line = *c != ' ' && *c != '\t';
      }
      if (nl) ++rb.line;
      s = stop;
    }
  }
  if (std::ferror(f.get())) throw InputError(path, rb.line, "", std::string("read error: ") + std::strerror(errno));
  if (rb.stop) return;
  // A last row without a line break was most likely cut off (a copy or an export that did not
  // finish): its last cell may be a shortened number. Refused rather than read as a sample.
  if (open_line) throw InputError(path, rb.line, "", kTruncatedFileProblem);
  csv_fini(&p, on_cell, on_record_end, &rb);
}

std::string_view trim_cell(std::string_view c) {
  while (!c.empty() && (c.front() == ' ' || c.front() == '\t' || c.front() == '\r')) c.remove_prefix(1);
  while (!c.empty() && (c.back() == ' ' || c.back() == '\t' || c.back() == '\r' || c.back() == '\0')) c.remove_suffix(1);
  if (c.size() >= 2 && c.front() == '"' && c.back() == '"') c = c.substr(1, c.size() - 2);
  return c;
}

bool parse_cell(std::string_view cell, double* value) {
  cell = trim_cell(cell);
  if (cell.empty()) {
    *value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (cell.front() == '+') cell.remove_prefix(1);
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), *value);
  if (r.ec == std::errc::result_out_of_range) return false;
  return r.ec == std::errc() && r.ptr == cell.data() + cell.size();
}

}  // namespace wallpush::logs
