#pragma once
/// dipte's error hierarchy. Every message names the offending value, where it came
/// from and what was expected. Registered as Python exceptions by the bindings
/// (dipte.Error, dipte.InputError, dipte.SolverError, dipte.ConvergenceError).
#include <stdexcept>
#include <string>

namespace dipte {

/// Base class of every error dipte throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Invalid input: a parameter out of range, a malformed file, a query outside a table.
class InputError : public Error {
 public:
  using Error::Error;
};

/// A numerical solver (CVODE, a linear solve) reported failure.
class SolverError : public Error {
 public:
  using Error::Error;
};

/// An iteration (Kepler's equation, a root or minimum search) did not converge.
class ConvergenceError : public Error {
 public:
  using Error::Error;
};

/// Shortest round-trip text of a double, for error messages ("0.1", "1e-300", "nan").
std::string format_value(double x);

/// Outside text as it may appear in a message: control bytes (a NUL would end the
/// message) and bytes that are not UTF-8 (a Latin-1 file) as \xNN, so that the text is valid
/// UTF-8 for Python; cut after max_length bytes with the full length said.
std::string printable(const std::string& text, std::size_t max_length = 120);

/// Throws InputError("<what> must be finite, got <x>") unless x is finite.
void require_finite(double x, const std::string& what);

/// Throws InputError unless x is finite and > 0.
void require_positive(double x, const std::string& what);

/// The same for a literal name: no string is built unless the check fails (hot paths,
/// such as the weights of every chart cell).
inline void require_finite(double x, const char* what) {
  if (!(x - x == 0)) require_finite(x, std::string(what));
}
inline void require_positive(double x, const char* what) {
  if (!(x > 0) || !(x - x == 0)) require_positive(x, std::string(what));
}

}  // namespace dipte
