// wallpush/logs/formats/ati.cpp: the ATI reader: metadata rows, counts to N and N m (or units as
// written), sensor faults and lost packets, time from the sequence.
#include "wallpush/logs/formats/ati.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <span>
#include <string_view>

#include "wallpush/logs/csv_reader.hpp"

namespace wallpush::logs::detail {

namespace {

/// The metadata rows' numbers (keys lower-case, "Key: value" or the value in the next cell).
using AtiMeta = std::map<std::string, double>;

/// The first metadata entry whose key holds `needle`.
std::optional<double> find_meta(const AtiMeta& meta, const std::string& needle) {
  for (const auto& [k, v] : meta)
    if (k.find(needle) != std::string::npos) return v;
  return std::nullopt;
}

/// Reads the file: the metadata rows before the header row (a row starting with "Status"), then
/// the rows.
RawTable read_ati_rows(const std::string& file, AtiMeta& meta) {
  RawTable t;
  bool header = false;
  read_csv_records(file, [&](std::span<const std::string_view> cells, int line) {
    if (!header) {
      const std::string first = lower(trim_cell(cells.empty() ? std::string_view() : cells[0]));
      if (first.rfind("status", 0) == 0) {
        for (auto c : cells) t.keys.emplace_back(trim_cell(c));
        if (t.keys.size() > 1 && t.keys.back().empty()) t.keys.pop_back();  // a header ending in a separator
        t.size_columns();
        t.hex[0] = true;  // "Status (hex)": hexadecimal with or without "0x"
        header = true;
        return true;
      }
      // Metadata: the key in the first cell (maybe "Key: value"), the value in the next.
      std::string key = first, value;
      if (const auto colon = key.find(':'); colon != std::string::npos) {
        value = key.substr(colon + 1);
        key = key.substr(0, colon);
      }
      if (cells.size() > 1 && value.find_first_not_of(' ') == std::string::npos) value = std::string(trim_cell(cells[1]));
      double v = 0;
      if (parse_cell(value, &v) && std::isfinite(v)) meta[key] = v;
      return true;
    }
    add_row(t, cells, line, file);
    return true;
  });
  if (!header) throw InputError(file, 0, "Status (hex)", "no ATI header row (a row starting with 'Status') was found");
  t.size_columns();
  return t;
}

/// Fx..Tz in N and N m. ATI's manuals describe them as counts (divide by the counts per unit),
/// but the demo program writes them already in N and N m ("13.82354") beside a counts per unit
/// of 1000000. Counts are integers: cells with decimals are taken as units as written.
void force_units(RawTable& t, const AtiMeta& meta) {
  const double cpf = find_meta(meta, "counts per unit force").value_or(1.0);
  const double cpt = find_meta(meta, "counts per unit torque").value_or(1.0);
  std::vector<std::size_t> ft;
  bool integers = true;
  for (std::size_t i = 0; i < t.keys.size(); ++i) {
    const std::string& k = t.keys[i];
    if (k.size() != 2 || (k[0] != 'F' && k[0] != 'T') || (k[1] != 'x' && k[1] != 'y' && k[1] != 'z')) continue;
    ft.push_back(i);
    for (double v : t.cols[i]) integers = integers && !(std::isfinite(v) && v != std::floor(v));
  }
  for (std::size_t i : ft) t.units[i] = t.keys[i][0] == 'F' ? "N" : "N m";
  if (ft.empty()) return;
  if (cpf == 1.0 && cpt == 1.0) {
    t.conversions.push_back("Fx..Tz: N and N m as written (no counts per unit in the metadata)");
  } else if (integers) {
    for (std::size_t i : ft)
      for (double& v : t.cols[i]) v /= t.keys[i][0] == 'F' ? cpf : cpt;
    t.notes.push_back("Fx..Tz are integer counts: divided by the counts per unit force " + num(cpf) + " and torque " +
                      num(cpt));
    t.conversions.push_back("Fx..Tz: integer counts -> N and N m (divided by the counts per unit force " + num(cpf) +
                            " and torque " + num(cpt) + ")");
  } else {
    t.notes.push_back("Fx..Tz have decimals, so they are not counts: read as N and N m as written (the counts per "
                      "unit force " + num(cpf) + " and torque " + num(cpt) + " not applied)");
    t.conversions.push_back("Fx..Tz: N and N m as written (cells with decimals are not counts; the counts per unit "
                            "force " + num(cpf) + " and torque " + num(cpt) + " not applied)");
  }
}

/// The "RDT Sequence" column ("RDTSequence": the demo program writes both; either name finds
/// it), -1 when there is none; notes the lost packets (gaps in the sequence).
int sequence_column(RawTable& t) {
  int seq = -1;
  for (std::size_t i = 0; i < t.keys.size() && seq < 0; ++i) {
    std::string k = lower(t.keys[i]);
    std::erase(k, ' ');
    if (k == "rdtsequence") {
      seq = static_cast<int>(i);
      t.alt_keys[i] = t.keys[i] == "RDT Sequence" ? "RDTSequence" : "RDT Sequence";
    }
  }
  if (seq >= 0 && !t.lines.empty()) {
    const auto& s = t.cols[static_cast<std::size_t>(seq)];
    double lost = 0;  // a double: sequence cells can be any number
    for (std::size_t r = 1; r < s.size(); ++r)
      if (s[r] > s[r - 1] + 1) lost += s[r] - s[r - 1] - 1;
    if (lost > 0) t.notes.push_back(num(lost) + " lost packet(s) (gaps in RDT Sequence)");
  }
  return seq;
}

/// Drops the rows whose status is non-zero (a sensor fault: they become dropouts). A status
/// that is not a number is an error (it would otherwise count as a fault).
void drop_faults(RawTable& t, const std::string& file) {
  if (t.cols.empty()) return;
  const int st = t.index("Status (hex)") >= 0 ? t.index("Status (hex)") : 0;
  t.check_numeric(static_cast<std::size_t>(st), file);
  std::vector<std::size_t> keep;
  std::size_t faults = 0;
  for (std::size_t r = 0; r < t.lines.size(); ++r)
    if (t.cols[static_cast<std::size_t>(st)][r] == 0) keep.push_back(r);
    else ++faults;
  if (!faults) return;
  for (auto& c : t.cols) {
    std::vector<double> n;
    n.reserve(keep.size());
    for (auto r : keep) n.push_back(c[r]);
    c = std::move(n);
  }
  std::vector<int> nl;
  for (auto r : keep) nl.push_back(t.lines[r]);
  t.lines = std::move(nl);
  t.notes.push_back(std::to_string(faults) + " sample(s) with a non-zero status (sensor fault) left out");
}

/// The time from the sequence and the RDT sample rate (Hz), when the metadata gives it: the
/// Time column is the receiving computer's clock (hh:mm:ss.mmm in 15.6 ms ticks on Windows:
/// repeated values), so the sensor's sequence is the time.
void sequence_time(RawTable& t, int seq, std::optional<double> rate) {
  if (seq < 0 || t.lines.empty() || !(rate && *rate > 0)) return;
  const auto& s = t.cols[static_cast<std::size_t>(seq)];
  t.derived_time.resize(s.size());
  for (std::size_t r = 0; r < s.size(); ++r) t.derived_time[r] = s[r] / *rate;
  t.time_key = "sequence";
  t.conversions.push_back("time: " + t.keys[static_cast<std::size_t>(seq)] + " / RDT Sample Rate (" + num(*rate) + " Hz) -> s");
  if (t.index("Time") >= 0)
    t.notes.push_back("time from " + t.keys[static_cast<std::size_t>(seq)] + " / RDT Sample Rate (" + num(*rate) +
                      " Hz); the host-clock Time column is not used");
}

}  // namespace

RawTable read_ati(const std::string& file) {
  AtiMeta meta;
  RawTable t = read_ati_rows(file, meta);
  force_units(t, meta);
  const int seq = sequence_column(t);
  drop_faults(t, file);
  sequence_time(t, seq, find_meta(meta, "sample rate"));
  if (t.time_key.empty()) t.time_key = "Time";
  return t;
}

}  // namespace wallpush::logs::detail
