#pragma once
/// Options and statistics of the CVODE integrations (pitch histories, reference
/// monodromies). The CVODE handles themselves are private (cpp/src/detail/cvode.hpp).
#include <string>

#include "dipte/choice.hpp"

namespace dipte {

enum class Method {
  adams,  ///< CVODE Adams-Moulton with fixed-point iteration (non-stiff; as MATLAB ode113)
  bdf,    ///< CVODE BDF with Newton iteration and a dense linear solver (stiff)
};
/// The names and descriptions of the values (dipte/choice.hpp): parse and to_string use them.
const ChoiceTable<Method>& method_choices();
Method parse_method(const std::string& name);
std::string to_string(Method method);

struct IntegratorOptions {
  Method method = Method::adams;
  double rtol = 1e-10;       ///< relative tolerance (> 0)
  double atol = 1e-12;       ///< absolute tolerance (> 0), in the state's units
  long max_steps = 100000;   ///< CVODE's step budget between two output times (> 0)
};
/// Throws InputError unless tolerances are finite and > 0 and max_steps > 0.
void validate(const IntegratorOptions& options);

/// CVODE's counters for one integration.
struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
};

}  // namespace dipte
