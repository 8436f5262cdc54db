// Text output for large files (meshes, VTU grids): numbers through
// std::to_chars into a buffer, since iostream formatting takes most of the
// time to write a mesh (docs/decisions/0028). Doubles are written in the
// shortest form that reads back to the same value.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <concepts>
#include <ostream>
#include <string_view>

namespace featc {

class TextWriter {
 public:
  explicit TextWriter(std::ostream& out) : out_(out) {}
  TextWriter(const TextWriter&) = delete;
  TextWriter& operator=(const TextWriter&) = delete;
  ~TextWriter() { flush(); }

  template <class T>
    requires std::integral<T> || std::floating_point<T>
  TextWriter& operator<<(T x) {
    room(kNumber);
    char* end = std::to_chars(buffer_.data() + used_, buffer_.data() + buffer_.size(), x).ptr;
    used_ = static_cast<std::size_t>(end - buffer_.data());
    return *this;
  }
  TextWriter& operator<<(char c) {
    room(1);
    buffer_[used_++] = c;
    return *this;
  }
  TextWriter& operator<<(std::string_view text) {
    room(text.size());
    if (text.size() > buffer_.size()) {
      out_.write(text.data(), static_cast<std::streamsize>(text.size()));
    } else {
      std::copy(text.begin(), text.end(), buffer_.data() + used_);
      used_ += text.size();
    }
    return *this;
  }

 private:
  static constexpr std::size_t kNumber = 32;  // the longest double or 64-bit integer, with room to spare

  void room(std::size_t n) {
    if (buffer_.size() - used_ < n) flush();
  }
  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(used_));
    used_ = 0;
  }

  std::ostream& out_;
  std::array<char, 1 << 16> buffer_;
  std::size_t used_ = 0;
};

}  // namespace featc
