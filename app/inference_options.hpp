#pragma once

#include <set>
#include <string>

#include "gw/model/model_config.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace gw::app {

// Every setting of the settings table (python/gwscene/settings_schema.json) as its command-line
// option, shared by every command that replans. Unset options keep the weight file's defaults.
class InferenceOptions {
 public:
  void add_to(CLI::App& cmd);
  // Applies the options given over `defaults`; throws UsageError on a bad combination.
  model::InferenceSettings resolve(const model::InferenceSettings& defaults) const;
  // Whether any setting was given on the command line.
  bool any_given() const { return !given_.empty(); }

 private:
  model::InferenceSettings values_;  // the options' values, for the settings in given_
  std::set<std::string> given_;      // names of the settings given
};

}  // namespace gw::app
