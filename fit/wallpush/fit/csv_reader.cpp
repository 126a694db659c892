// wallpush/fit/csv_reader.cpp: libcsv-driven record reading with line numbers (large files
// tokenised on a second thread, the records handed to the caller's thread in order).
#include "wallpush/fit/csv_reader.hpp"

#include <csv.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "wallpush/error.hpp"
#include "wallpush/limits.hpp"

namespace wallpush::fit {

namespace {

/// Records as libcsv tokenised them, a batch at a time: the cells back to back in `text`.
struct Batch {
  std::string text;                  // cell contents, back to back
  std::vector<std::size_t> ends;     // end offset of each cell in text
  std::vector<std::size_t> records;  // per record: the cells up to its end (index into ends)
  std::vector<int> lines;            // per record: the line it starts on
  std::exception_ptr error;          // what ended the reading after these records
  bool last = false;                 // nothing follows
};

/// A batch is handed on once it holds this many bytes of cells (and its last record is complete).
constexpr std::size_t kBatchBytes = std::size_t{1} << 18;

/// State shared with libcsv's callbacks: the batch being filled, the record being assembled.
struct RecordBuilder {
  Batch batch;
  std::size_t record_begin = 0;  // first cell of the record being assembled (index into batch.ends)
  int line = 0;                  // physical line being fed
  int record_line = 0;           // line the current record started on
  std::size_t pending = 0;       // bytes fed since the last record ended

  bool in_record() const { return batch.ends.size() > record_begin; }
  void cell(const char* s, std::size_t n) {
    if (!in_record()) record_line = line;
    if (n) batch.text.append(s, n);
    batch.ends.push_back(batch.text.size());
  }
  void end_record() {
    batch.records.push_back(batch.ends.size());
    batch.lines.push_back(record_line);
    record_begin = batch.ends.size();
    pending = 0;
  }
  /// The batch so far (complete records only), the builder left with an empty one (with room
  /// for a batch of short cells: growing it by doubling copied its text once more).
  Batch take() {
    Batch b = std::move(batch);
    batch = Batch{};
    batch.text.reserve(kBatchBytes + kBatchBytes / 4);
    batch.ends.reserve(kBatchBytes / 8);
    record_begin = 0;
    return b;
  }
};

void on_cell(void* s, std::size_t n, void* data) {
  static_cast<RecordBuilder*>(data)->cell(static_cast<const char*>(s), s ? n : 0);
}
void on_record_end(int, void* data) { static_cast<RecordBuilder*>(data)->end_record(); }

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

using RecordSink = std::function<bool(std::span<const std::string_view>, int)>;

/// Tokenises `path` with libcsv into batches, handing each to `emit` (false: stop reading). The
/// last batch has `last` set and carries the error that ended the reading, if any, after the
/// records read before it (so they reach the sink first, as when read in one go).
void tokenise(const std::string& path, std::FILE* f, const std::function<bool(Batch&&)>& emit) {
  RecordBuilder rb;
  bool stop = false;
  try {
    csv_parser p;
    if (csv_init(&p, CSV_APPEND_NULL) != 0) throw std::bad_alloc();
    struct ParserFree {
      csv_parser* p;
      ~ParserFree() { csv_free(p); }
    } guard{&p};
    // Feed one physical line at a time so every record knows its line number; libcsv keeps
    // quoted fields that span lines intact across calls.
    // 64 KiB, not zero-filled: a 1 MiB zeroed buffer per file cost more than reading a small file
    // (70 % of the time of the fuzz targets, in memset and page faults).
    constexpr std::size_t kChunk = 1 << 16;
    const auto chunk = std::make_unique_for_overwrite<char[]>(kChunk);
    rb.line = 1;
    std::size_t got = 0;
    bool open_line = false;  // the last line read so far has content and no line end yet
    while (!stop && (got = std::fread(chunk.get(), 1, kChunk, f)) > 0) {
      const char* s = chunk.get();
      const char* end = s + got;
      while (s < end && !stop) {
        const char* nl = static_cast<const char*>(std::memchr(s, '\n', static_cast<std::size_t>(end - s)));
        const char* next = nl ? nl + 1 : end;
        const auto n = static_cast<std::size_t>(next - s);
        // libcsv holds a record until it ends: bound it, so a file without line breaks (binary
        // data, a sparse file of zeros) is refused instead of filling the memory.
        rb.pending += n;
        if (rb.pending > kMaxCsvRecordBytes)
          throw InputError(path, rb.in_record() ? rb.record_line : rb.line, "",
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
          for (const char* c = next; c > s; --c)
            if (c[-1] == '\r') {  // old Mac line ends
              from = c;
              open_line = false;
              break;
            }
          for (const char* c = from; c < next && !open_line; ++c) open_line = *c != ' ' && *c != '\t';
        }
        if (nl) ++rb.line;
        s = next;
        if (rb.batch.text.size() >= kBatchBytes && !rb.in_record()) stop = !emit(rb.take());
      }
    }
    if (!stop) {
      if (std::ferror(f)) throw InputError(path, rb.line, "", std::string("read error: ") + std::strerror(errno));
      // A last row without a line break was most likely cut off (a copy or an export that did
      // not finish): its last cell may be a shortened number. Refused rather than read as a sample.
      if (open_line) throw InputError(path, rb.line, "", kTruncatedFileProblem);
      csv_fini(&p, on_cell, on_record_end, &rb);
    }
  } catch (...) {
    rb.batch.error = std::current_exception();
  }
  if (stop) return;
  // The records of an unfinished one (an error inside it) are not handed on.
  rb.batch.ends.resize(rb.record_begin);
  rb.batch.last = true;
  emit(rb.take());
}

/// Hands the batch's records to the sink; false when it stops the reading. Rethrows the
/// batch's error after its records.
bool deliver(const Batch& b, const RecordSink& sink, std::vector<std::string_view>* views) {
  std::size_t cell = 0, begin = 0;
  for (std::size_t r = 0; r < b.records.size(); ++r) {
    views->clear();
    for (; cell < b.records[r]; ++cell) {
      views->emplace_back(b.text.data() + begin, b.ends[cell] - begin);
      begin = b.ends[cell];
    }
    if (!sink(*views, b.lines[r])) return false;
  }
  if (b.error) std::rethrow_exception(b.error);
  return true;
}

/// Batches from the tokenising thread to the caller's, at most kDepth waiting.
class BatchQueue {
 public:
  /// False when the consumer has gone (stop tokenising).
  bool push(Batch&& b) {
    std::unique_lock lock(mutex_);
    room_.wait(lock, [&] { return queue_.size() < kDepth || closed_; });
    if (closed_) return false;
    queue_.push_back(std::move(b));
    ready_.notify_one();
    return true;
  }
  Batch pop() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !queue_.empty(); });
    Batch b = std::move(queue_.front());
    queue_.pop_front();
    room_.notify_one();
    return b;
  }
  /// The consumer stops: a waiting or later push returns false.
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    room_.notify_all();
  }

 private:
  static constexpr std::size_t kDepth = 4;
  std::mutex mutex_;
  std::condition_variable room_, ready_;
  std::deque<Batch> queue_;
  bool closed_ = false;
};

/// Files at least this large are tokenised on a second thread while the caller's thread
/// converts the cells (libcsv is two thirds of reading a canonical log): the records reach the
/// sink in the same order and with the same errors either way.
constexpr std::uintmax_t kPipelineBytes = std::uintmax_t{4} << 20;

}  // namespace

void read_csv_records(const std::string& path, const RecordSink& on_record) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) throw InputError(path, 0, "", std::string("cannot open the file: ") + std::strerror(errno));
  std::vector<std::string_view> views;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size < kPipelineBytes) {
    tokenise(path, f.get(), [&](Batch&& b) { return deliver(b, on_record, &views); });
    return;
  }
  BatchQueue queue;
  std::thread tokeniser([&] { tokenise(path, f.get(), [&](Batch&& b) { return queue.push(std::move(b)); }); });
  struct Join {  // on every way out, the tokeniser is told to stop and waited for
    BatchQueue* q;
    std::thread* t;
    ~Join() {
      q->close();
      t->join();
    }
  } join{&queue, &tokeniser};
  for (;;) {
    const Batch b = queue.pop();
    if (!deliver(b, on_record, &views) || b.last) return;
  }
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

}  // namespace wallpush::fit
