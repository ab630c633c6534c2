#pragma once
// Text from the Qt-free libraries (UTF-8 std::string_view: key paths, symbols, units) as QString.
#include <QString>
#include <string_view>

namespace vsa::widgets {

inline QString utf8(std::string_view text) {
  return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

}  // namespace vsa::widgets
