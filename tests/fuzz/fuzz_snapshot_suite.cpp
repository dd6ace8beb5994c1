// The screenshot suite reader (gwdebug check), a run's plan (eval --resume's run.json) and a
// closed-loop unit file (its JSON record) on arbitrary bytes.
#include "fuzz_input.hpp"
#include "gw/check/snapshot_suite.hpp"
#include "gw/eval/closed_loop_unit.hpp"
#include "gw/eval/run_store.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = gw::fuzz::as_text(data, size);
  gw::fuzz::expect_load_error_or_success([&] {
    (void)gw::check::parse_snapshot_suite(text, "fuzz/suite.json", {{"X", "x"}});
  });
  gw::fuzz::expect_load_error_or_success(
      [&] { (void)gw::eval::parse_run_plan(text, "fuzz/run.json"); });
  gw::fuzz::expect_load_error_or_success(
      [&] { (void)gw::eval::parse_closed_loop_unit(text, "fuzz/unit.closed_loop.json"); });
  return 0;
}
