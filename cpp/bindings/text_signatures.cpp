// Text signatures (docs/contributing.md, "Signatures and reprs"): pybind11 writes a function's
// signature into its docstring ("state(self: Orbit, t: float) -> OrbitState"), which
// inspect.signature cannot read. Once every binding exists, each function of the module, its
// submodules and their classes gets CPython's text signature in front of that docstring,
// "state(self, t)\n--\n\n", from its function record (the py::arg names and defaults):
// __text_signature__ is then "(self, t)" and __doc__, which CPython gives without that prefix,
// is unchanged (help() and pybind11-stubgen read the typed line as before).
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>

#include "register.hpp"

namespace py = pybind11;

namespace dipte::bindings {
namespace {

// A default a text signature can hold: one ast.literal_eval reads back (inspect.signature
// refuses the whole signature otherwise), a list or tuple of such included. nan and inf have
// no literal.
bool is_literal(py::handle value) {
  if (value.is_none() || PyBool_Check(value.ptr()) || PyLong_CheckExact(value.ptr()) ||
      PyUnicode_CheckExact(value.ptr())) {
    return true;
  }
  if (PyList_CheckExact(value.ptr()) || PyTuple_CheckExact(value.ptr())) {
    for (const auto item : value) {
      if (!is_literal(item)) return false;
    }
    return true;
  }
  return PyFloat_CheckExact(value.ptr()) && std::isfinite(PyFloat_AS_DOUBLE(value.ptr()));
}

// "(self, t, options=..., *, xtol=1e-10)" from the record's argument names, defaults, keyword-
// only mark and *args/**kwargs; an overload chain gives "(*args, **kwargs)" (its docstring lists
// the overloads); "" where an argument has no name (then no text signature is written).
std::string text_signature(const py::detail::function_record& rec) {
  if (rec.next != nullptr) return "(*args, **kwargs)";
  const std::size_t named = rec.nargs - rec.has_args - rec.has_kwargs;
  std::string out;
  const auto add = [&out](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  for (std::size_t i = 0; i < named; ++i) {
    if (i == rec.nargs_pos) add(rec.has_args ? "*args" : "*");
    const char* name = i < rec.args.size() ? rec.args[i].name : nullptr;
    if (name == nullptr && i == 0 && rec.is_method) name = "self";
    if (name == nullptr || name[0] == '\0') return "";
    std::string param = name;
    if (i < rec.args.size() && rec.args[i].value) {
      const py::handle value = rec.args[i].value;
      // Not a literal (an enum, a struct, a list of structs, an array, nan): `...`, as the stubs show it.
      param += "=" + (is_literal(value) ? std::string(py::repr(value)) : std::string("..."));
    }
    add(param);
    if (rec.nargs_pos_only > 0 && i + 1 == rec.nargs_pos_only) add("/");
  }
  if (rec.has_args && rec.nargs_pos >= named) add("*args");
  if (rec.has_kwargs) add("**kwargs");
  return "(" + out + ")";
}

// The pybind11 function behind a module attribute or a class attribute (a method is wrapped in
// an instancemethod, a static method in a staticmethod), or nullptr.
PyObject* bound_function(py::handle attribute) {
  PyObject* f = attribute.ptr();
  if (PyInstanceMethod_Check(f)) f = PyInstanceMethod_GET_FUNCTION(f);
  if (Py_IS_TYPE(f, &PyStaticMethod_Type)) {
    const py::object inner = py::reinterpret_borrow<py::object>(f).attr("__func__");
    f = inner.ptr();  // owned by the staticmethod
  }
  if (!PyCFunction_Check(f)) return nullptr;
  return py::detail::function_record_ptr_from_PyObject(PyCFunction_GET_SELF(f)) ? f : nullptr;
}

void add_text_signature(PyObject* function, std::set<PyMethodDef*>& done) {
  auto* cfunction = reinterpret_cast<PyCFunctionObject*>(function);
  PyMethodDef* def = cfunction->m_ml;
  if (!done.insert(def).second) return;  // the same function under a second name
  const auto* rec = py::detail::function_record_ptr_from_PyObject(PyCFunction_GET_SELF(function));
  const std::string signature = text_signature(*rec);
  if (signature.empty()) return;
  const char* doc = def->ml_doc;
  const std::string text = std::string(def->ml_name) + signature + "\n--\n\n" + (doc ? doc : "");
  char* copy = strdup(text.c_str());  // pybind11 frees ml_doc with std::free, as it strdup()s it
  if (copy == nullptr) throw std::bad_alloc();
  std::free(const_cast<char*>(doc));
  def->ml_doc = copy;
}

void add_to_scope(py::handle scope, const std::string& module_name, std::set<PyMethodDef*>& done) {
  // A class's own dict (its __dict__ is a read-only mappingproxy, not a dict) or a module's.
  const py::dict members = PyType_Check(scope.ptr())
                               ? py::reinterpret_borrow<py::dict>(reinterpret_cast<PyTypeObject*>(scope.ptr())->tp_dict)
                               : py::reinterpret_borrow<py::dict>(scope.attr("__dict__"));
  for (const auto item : members) {
    const py::handle value = item.second;
    if (PyObject* f = bound_function(value)) {
      add_text_signature(f, done);
    } else if (PyType_Check(value.ptr()) && py::hasattr(value, "__module__") &&
               py::str(value.attr("__module__")).cast<std::string>() == module_name &&
               py::str(item.first).cast<std::string>() == py::str(value.attr("__name__")).cast<std::string>()) {
      add_to_scope(value, module_name, done);  // a class defined here (nested classes too)
    }
  }
}

}  // namespace

void add_text_signatures(py::module_& m) {
  std::set<PyMethodDef*> done;
  const std::string name = py::str(m.attr("__name__"));
  add_to_scope(m, name, done);
  for (const auto item : py::reinterpret_borrow<py::dict>(m.attr("__dict__"))) {
    if (!PyModule_Check(item.second.ptr())) continue;
    const std::string sub = py::str(item.second.attr("__name__"));
    if (sub.rfind(name + ".", 0) == 0) add_to_scope(item.second, sub, done);  // dipte._core.aero
  }
}

}  // namespace dipte::bindings
