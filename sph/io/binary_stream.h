// Raw binary encoding of checkpoint state: numbers are stored as their bytes
// (no text round trip), so a restored double is bit-identical. The reader
// checks every length against what is left and throws BinaryFormatError.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace floatsph {

// Types stored as their bytes: trivially copyable ones and fixed-size
// Eigen vectors, matrices and quaternions (plain arrays of doubles).
template <class T>
struct IsFixedEigen : std::false_type {};
template <class S, int R, int C, int O, int MR, int MC>
struct IsFixedEigen<Eigen::Matrix<S, R, C, O, MR, MC>>
    : std::bool_constant<(R > 0 && C > 0 && std::is_trivially_copyable_v<S>)> {};
template <class S, int O>
struct IsFixedEigen<Eigen::Quaternion<S, O>> : std::true_type {};
template <class T>
concept RawBytes = std::is_trivially_copyable_v<T> || IsFixedEigen<T>::value;

struct BinaryFormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class BinaryWriter {
 public:
  template <class T>
  requires RawBytes<T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes_.append(p, sizeof(T));
  }
  template <class T>
  requires RawBytes<T>
  void put_vector(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put_string(std::string_view s) {
    put<std::uint64_t>(s.size());
    bytes_.append(s.data(), s.size());
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class BinaryReader {
 public:
  explicit BinaryReader(std::string_view bytes) : bytes_(bytes) {}

  template <class T>
  requires RawBytes<T> T get() {
    T v;
    std::memcpy(static_cast<void*>(&v), take(sizeof(T)), sizeof(T));
    return v;
  }
  template <class T>
  requires RawBytes<T>
  void get(T& v) { v = get<T>(); }
  template <class T>
  requires RawBytes<T>
  void get_vector(std::vector<T>& v) {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > (bytes_.size() - pos_) / sizeof(T)) throw BinaryFormatError("truncated data");
    v.resize(n);
    if (n > 0) std::memcpy(static_cast<void*>(v.data()), take(n * sizeof(T)), n * sizeof(T));
  }
  std::string get_string() {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > bytes_.size() - pos_) throw BinaryFormatError("truncated data");
    return std::string(take(n), n);
  }
  bool at_end() const { return pos_ == bytes_.size(); }
  std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  const char* take(std::size_t n) {
    if (n > bytes_.size() - pos_) throw BinaryFormatError("truncated data");
    const char* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }

  std::string_view bytes_;
  std::size_t pos_ = 0;
};

}  // namespace floatsph
