#pragma once
// The bytes of a spec, checked before yaml-cpp sees them: a YAML 1.2 stream is Unicode text of
// printable characters, and a spec's names go into JSON and glTF, which must be UTF-8. yaml-cpp
// 0.7 lets through some bytes that are not UTF-8, reads UTF-16 and UTF-32 silently, and does
// not take a lone CR as a line break, so all of that is settled here.

#include <string>

namespace scriptmotion {

/// The spec text as yaml-cpp is to read it: a leading UTF-8 byte order mark dropped and each
/// lone CR (a YAML 1.2 line break) made LF, so that lines and columns stay those of the file.
/// Throws SpecError "FILE:LINE:COL: error: ..." at the first byte that is not UTF-8 (stray,
/// truncated or overlong sequences, surrogates, above U+10FFFF) or not a printable character
/// (C0 controls but tab, LF and CR; DEL; C1 controls but NEL; U+FFFE, U+FFFF), and at 1:1 for
/// a UTF-16 or UTF-32 byte order mark. Columns count bytes, as yaml-cpp's do.
std::string checked_spec_text(const std::string& text, const std::string& file);

}  // namespace scriptmotion
