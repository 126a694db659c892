// tests/fuzz/fuzz_scenario.cpp: libFuzzer target for the scenario loader (src/wallpush/scenario.hpp
// load_scenario, strict YAML) followed by resolve_gains (the LQR design or the given gains), as
// `wallpush run` does before simulating. Vehicle files resolve beside the input and in vehicles/.
#include "fuzz_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wallpush;
  fuzz::write_yaml_companions();
  const std::string path = fuzz::write_file("scenario.yaml", data, size);
  Scenario s;
  if (fuzz::accepts([&] {
        s = load_scenario(path);
        resolve_gains(s);
      }))
    fuzz::check_scenario(s);
  return 0;
}
