#pragma once
// Where encoded bytes go, a piece at a time: the output files take them as
// they come (output_set::write_with), so that no encoder holds a whole
// file of ten million vertices (800 MB of OBJ text, 480 MB of glTF
// buffer).

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace posetween::scene {

using byte_sink = std::function<void(std::string_view)>;

/// Bytes built in `buffer` and, with a sink, handed to it whenever a piece
/// of about 4 MiB is ready (and at the end): a frame of ten million
/// vertices is never held whole (as OBJ text, 800 MB). Without a sink the
/// whole stays in `buffer`.
class byte_stream {
 public:
  byte_stream(std::string& buffer, const byte_sink* put) : s(buffer), put_(put) { s.clear(); }
  std::string& s;
  /// At the end of a line or record: hands the buffer on once it is full.
  void step() {
    if (put_ && s.size() >= (std::size_t(4) << 20)) flush();
  }
  void finish() {
    if (put_ && !s.empty()) flush();
  }

 private:
  void flush() {
    (*put_)(s);
    s.clear();
  }
  const byte_sink* put_;
};

}  // namespace posetween::scene
