#pragma once
// Small RAII and helper layer over the HDF5 C API for the results writer and its readers.
//
// Thread safety: the Debian HDF5 build is not thread-safe; only one thread (the writer, or a
// reader in a test) may use these at a time.

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace storesep::sweep::h5 {

/// Owns an hid_t and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer, const std::string& what);
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept;
  ~Handle() { Reset(); }
  hid_t Id() const { return id_; }
  operator hid_t() const { return id_; }
  void Reset();

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

/// Throws std::runtime_error naming `what` when status < 0.
void Check(herr_t status, const std::string& what);

/// Variable-length UTF-8 string type.
Handle StringType();

/// Writes a scalar attribute on `object`.
void WriteAttribute(hid_t object, const std::string& name, const std::string& value);
void WriteAttribute(hid_t object, const std::string& name, double value);
void WriteAttribute(hid_t object, const std::string& name, std::int64_t value);

/// Reads a scalar attribute (throws if absent).
std::string ReadStringAttribute(hid_t object, const std::string& name);
double ReadDoubleAttribute(hid_t object, const std::string& name);
std::int64_t ReadIntAttribute(hid_t object, const std::string& name);

}  // namespace storesep::sweep::h5
