#pragma once
// Indented C++ text. Every line written goes at the current depth (two spaces a level);
// text holding newlines is indented line by line.
#include <string>
#include <string_view>
#include <vector>

namespace meshswap::plugin {

class CodeWriter {
 public:
  void line(std::string_view text = "");
  /// Writes `text` (ending in "{") and indents what follows.
  void open(std::string_view text);
  /// Un-indents and writes `text`.
  void close(std::string_view text = "}");
  /// A doc comment ("/// " lines); nothing for an empty doc.
  void doc(std::string_view text);
  /// An access specifier, one space in from the class.
  void access(std::string_view specifier);

  /// The column the next line starts at.
  int column() const { return 2 * depth_; }

  const std::string& text() const { return text_; }

 private:
  std::string text_;
  int depth_ = 0;
};

/// "head(item, item)tail" on one line if it fits in `width` columns from column `indent`, else
/// the items on continuation lines four columns further in, as many a line as fit.
std::string wrap_list(std::string_view head, const std::vector<std::string>& items,
                      std::string_view tail, int indent, int width = 100);

/// "condition ? if_true : if_false", broken before "?" and ":" when it does not fit. Callers
/// append what follows (";").
std::string wrap_choice(const std::string& condition, const std::string& if_true,
                        const std::string& if_false, int indent, int width = 99);

}  // namespace meshswap::plugin
