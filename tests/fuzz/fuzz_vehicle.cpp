// tests/fuzz/fuzz_vehicle.cpp: libFuzzer target for the vehicle file (load_vehicle_file, as read
// by `wallpush design --vehicle` and `wallpush fit --vehicle`) followed by the default
// contact-yaw design on the accepted vehicle (which may fail, with a message, never crash).
#include "fuzz_yaml.hpp"
#include "wallpush/design.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wallpush;
  const std::string path = fuzz::write_file("vehicle.yaml", data, size);
  VehicleParams v;
  if (!fuzz::accepts([&] { v = load_vehicle_file(path); })) return 0;
  fuzz::check_vehicle(v);
  const ContactYawDesign d = design_contact_yaw(v, DesignInputs{});
  if (d.ok() && (!d.K.allFinite() || !d.N.allFinite())) fuzz::broken("a successful design has non-finite gains");
  if (!d.ok() && d.message.empty()) fuzz::broken("a failed design without a message");
  return 0;
}
