#include "dipte/choice.hpp"

#include "dipte/aero/gas_surface.hpp"
#include "dipte/atmosphere.hpp"
#include "dipte/basis_fit.hpp"
#include "dipte/coefficient_source.hpp"
#include "dipte/config.hpp"
#include "dipte/errors.hpp"
#include "dipte/fit_target.hpp"
#include "dipte/floquet.hpp"
#include "dipte/forcing.hpp"
#include "dipte/integrator.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/parameters.hpp"
#include "dipte/roll_yaw.hpp"
#include "dipte/sweep.hpp"
#include "dipte/uncertain.hpp"

namespace dipte {

std::vector<std::string> ChoiceList::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries) out.push_back(e.first);
  return out;
}

namespace {

// "a, b or c" of the items.
std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == items.size() ? " or " : ", ") + items[i];
  }
  return out;
}

}  // namespace

std::string ChoiceList::alternatives() const {
  std::vector<std::string> quoted;
  for (const auto& e : entries) quoted.push_back("'" + e.first + "'");
  return joined(quoted);
}

std::string ChoiceList::described() const {
  std::vector<std::string> items;
  for (const auto& e : entries) items.push_back(e.first + " (" + e.second + ")");
  return joined(items);
}

void ChoiceList::refuse(const std::string& name, const std::string& where) const {
  throw InputError((where.empty() ? "" : where + ": ") + what + " must be " + alternatives() + ", got '" +
                   printable(name) + "'; did you mean '" + nearest_name(name, names()) + "'?");
}

const std::vector<ChoiceList>& choice_lists() {
  static const std::vector<ChoiceList> all = {
      interpolation_choices().list(),      source_choices().list(),
      sampling_choices().list(),           forcing_choices().list(),
      method_choices().list(),             sweep_path_choices().list(),
      basis_family_choices().list(),       argument_scaling_choices().list(),
      fit_target_choices().list(),         distribution_choices().list(),
      sampling_method_choices().list(),    roll_yaw_reference_choices().list(),
      aero_model_choices().list(),         moment_curve_choices().list(),
      axis_scale_choices().list(),         aero::gas_surface_model_choices().list(),
      // The names of results, not of inputs: the classes by code.
      stability_class_choices().list(),    roll_yaw_class_choices().list(),
  };
  return all;
}

const ChoiceList& choice_list(const std::string& key) {
  std::vector<std::string> keys;
  for (const auto& c : choice_lists()) {
    if (c.key == key) return c;
    keys.push_back(c.key);
  }
  throw InputError("unknown choice '" + printable(key) + "'; did you mean '" + nearest_name(key, keys) + "'?");
}

std::string check_choice(const std::string& key, const std::string& name, const std::string& where) {
  const ChoiceList& list = choice_list(key);
  for (const auto& e : list.entries) {
    if (e.first == name) return name;
  }
  list.refuse(name, where);
}

}  // namespace dipte
