#pragma once
// Text files as UTF-8: what a Unicode byte-order mark says a file is.
// Windows tools write OBJ in UTF-16 (assimp's test models have one,
// box_UTF16BE.obj) or UTF-8 with a mark; the readers and the OBJ frames'
// template (which copies START's lines) take UTF-8 without one.

#include <string>

namespace posetween::scene {

/// `bytes` as UTF-8 without a byte-order mark: UTF-16 text (big or little
/// endian, told by its mark) transcoded (an unpaired surrogate becomes
/// U+FFFD), a UTF-8 mark dropped, anything else returned as it is. Throws
/// io_error("PATH: ...") for UTF-16 text of an odd number of bytes.
std::string as_utf8(const std::string& path, std::string bytes);

}  // namespace posetween::scene
