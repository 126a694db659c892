// wallpush/study/merge.cpp: checks the parts (part.json of each shard), then writes the results
// from all their blocks.
#include "wallpush/study/merge.hpp"

#include <algorithm>
#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "wallpush/error.hpp"
#include "wallpush/output.hpp"
#include "wallpush/output_files.hpp"
#include "wallpush/study/block_store.hpp"
#include "wallpush/study/sweep_writers.hpp"

namespace wallpush::study {

namespace fs = std::filesystem;
using nlohmann::json;
using detail::BlockStore;

SweepReport merge_parts(const std::vector<fs::path>& parts, const fs::path& out, bool plots, const SweepLimits& limits) {
  if (parts.empty()) throw InputError("", 0, "DIR", "give the shard folders to merge");
  // A part inside the output folder would go with the old folder when the merge replaces it.
  for (const auto& p : parts) refuse_inside_output(p, "parts", out, "the merge");
  std::vector<json> pj;
  for (const auto& d : parts) {
    const fs::path f = d / "part.json";
    std::error_code ec;  // a name the file system refuses is no part either
    if (!fs::exists(f, ec)) throw InputError(d.string(), 0, "", "is not a sweep part (no part.json)");
    try {
      pj.push_back(json::parse(detail::read_text(f)));
    } catch (const json::exception& e) {
      throw InputError(f.string(), 0, "", std::string("unreadable: ") + e.what());
    }
  }
  const std::string hash = pj[0].value("inputs_hash", std::string());
  const int n = pj[0].value("shards", 0);
  std::vector<BlockStore> stores(static_cast<std::size_t>(std::max(n, 1)));
  std::vector<bool> seen(stores.size(), false);
  SweepReport rep;
  double wall = 0;
  int jobs = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const fs::path f = parts[i] / "part.json";
    const std::string h = pj[i].value("inputs_hash", std::string());
    if (h != hash)
      throw InputError(f.string(), 0, "inputs_hash", "belongs to another sweep (inputs hash " + h + ", " +
                                                         (parts[0] / "part.json").string() + " has " + hash + "): refusing to merge");
    if (pj[i].value("shards", 0) != n) throw InputError(f.string(), 0, "shards", "parts were split into different numbers of shards");
    const int k = pj[i].value("shard", -1);
    if (k < 0 || k >= n) throw InputError(f.string(), 0, "shard", "shard index out of range");
    if (seen[static_cast<std::size_t>(k)]) throw InputError(f.string(), 0, "shard", "shard " + std::to_string(k) + " is given twice");
    if (!pj[i].value("complete", false))
      throw InputError(f.string(), 0, "complete", "shard " + std::to_string(k) + " did not finish: run it again with --resume");
    seen[static_cast<std::size_t>(k)] = true;
    stores[static_cast<std::size_t>(k)].dir = parts[i];
    rep.runs_run += pj[i].value("runs_run", std::uint64_t{0});
    rep.steps += pj[i].value("steps", std::int64_t{0});
    wall = std::max(wall, pj[i].value("wall_time_s", 0.0));
    jobs += pj[i].value("jobs", 1);
  }
  for (int k = 0; k < n; ++k)
    if (!seen[static_cast<std::size_t>(k)]) throw InputError("", 0, "DIR", "shard " + std::to_string(k) + " of " + std::to_string(n) + " is missing");
  const YAML::Node root = YAML::Load(pj[0].value("sweep", std::string()));
  SweepSpec spec = parse_sweep(root, "", "");
  spec.scenario_base_dir = pj[0].value("scenario_base_dir", std::string());
  spec.inputs_hash = hash;
  for (auto& st : stores) st.n_axes = spec.axes.size(), st.seeds = spec.seeds;
  rep.wall_time_s = wall;
  rep.jobs = jobs;
  rep.name = spec.name;
  rep.out = out;
  json timing = detail::timing_json(rep, n);
  timing["merged_from"] = parts.size();
  check_sweep_size(spec, limits);
  OutputDirectory dir(out, "sweep.json");  // published whole, or not at all
  detail::finalise(spec, stores, dir.path(), plots, timing, rep);
  dir.commit();
  return rep;
}

}  // namespace wallpush::study
