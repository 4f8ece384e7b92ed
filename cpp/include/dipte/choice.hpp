#pragma once
/// One table per choice: an enum's values, each with its name and a description. parse_* and
/// to_string, their error messages, the configuration's allowed values and help, the Python
/// layer's choices (dipte._core.choices(): the command line's `choices=` and the stubs'
/// Literal types) all come from it, so that no name is typed twice.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace dipte {

template <class E>
struct Choice {
  E value;
  const char* name;         ///< as written in configurations, on the command line and in Python
  const char* description;  ///< what it means, for help texts
};

/// A choice's table without its enum type: what dipte._core.choices() and the configuration see.
struct ChoiceList {
  std::string key;   ///< identifier of the table ("forcing", "sweep_path")
  std::string what;  ///< its name in messages ("forcing", "sweep path")
  std::vector<std::pair<std::string, std::string>> entries;  ///< (name, description) in table order
  std::vector<std::string> names() const;
  /// "'a', 'b' or 'c'".
  std::string alternatives() const;
  /// "a (what a is), b (what b is) or c (...)", for help texts.
  std::string described() const;
  /// The InputError of a name not in the table: "[where: ]<what> must be 'a', 'b' or 'c', got
  /// '<name>'; did you mean '<nearest>'?".
  [[noreturn]] void refuse(const std::string& name, const std::string& where = "") const;
};

template <class E>
class ChoiceTable {
 public:
  ChoiceTable(const char* key, const char* what, std::vector<Choice<E>> entries)
      : entries_(std::move(entries)), list_{key, what, {}} {
    for (const auto& c : entries_) list_.entries.emplace_back(c.name, c.description);
  }
  const ChoiceList& list() const { return list_; }
  const std::vector<Choice<E>>& entries() const { return entries_; }
  std::vector<std::string> names() const { return list_.names(); }
  /// "'a', 'b' or 'c'" (ChoiceList::alternatives), e.g. for the bindings' docstrings.
  std::string alternatives() const { return list_.alternatives(); }
  /// The value named `name`; InputError naming it, `where` it came from (when not empty) and
  /// the valid names otherwise.
  E parse(const std::string& name, const std::string& where = "") const {
    for (const auto& c : entries_) {
      if (name == c.name) return c.value;
    }
    list_.refuse(name, where);
  }
  /// The name of `value` ("?" for a value outside the table, which no enum of it holds).
  std::string name(E value) const {
    for (const auto& c : entries_) {
      if (c.value == value) return c.name;
    }
    return "?";
  }

 private:
  std::vector<Choice<E>> entries_;
  ChoiceList list_;
};

/// Defines `const ChoiceTable<E>& function()`, the table of (value, name, description) rows
/// given after `what`, built once:
///   DIPTE_CHOICE_TABLE(Forcing, forcing_choices, "forcing", "forcing",
///                      {Forcing::kepler, "kepler", "..."}, {Forcing::none, "none", "..."})
#define DIPTE_CHOICE_TABLE(E, function, key, what, ...)              \
  const ChoiceTable<E>& function() {                                 \
    static const ChoiceTable<E> choice_table(key, what, {__VA_ARGS__}); \
    return choice_table;                                             \
  }

/// Every choice table of the engine, in documentation order.
const std::vector<ChoiceList>& choice_lists();
/// The table of that key ("forcing"); InputError with the nearest key otherwise.
const ChoiceList& choice_list(const std::string& key);
/// `name` when it is a name of the table `key`; else its InputError (ChoiceList::refuse), which
/// names `where` when it is not empty.
std::string check_choice(const std::string& key, const std::string& name, const std::string& where = "");

}  // namespace dipte
