#include "code_writer.hpp"

namespace meshswap::plugin {

void CodeWriter::line(std::string_view text) {
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find('\n', start);
    const std::string_view piece = text.substr(start, end - start);
    if (!piece.empty()) text_.append(static_cast<std::size_t>(2 * depth_), ' ').append(piece);
    text_ += '\n';
    if (end == std::string_view::npos) return;
    start = end + 1;
  }
}

void CodeWriter::open(std::string_view text) {
  line(text);
  ++depth_;
}

void CodeWriter::close(std::string_view text) {
  --depth_;
  line(text);
}

void CodeWriter::doc(std::string_view text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.remove_suffix(1);
  if (text.empty()) return;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find('\n', start);
    const std::string_view piece = text.substr(start, end - start);
    line(piece.empty() ? std::string("///") : "/// " + std::string(piece));
    if (end == std::string_view::npos) return;
    start = end + 1;
  }
}

void CodeWriter::access(std::string_view specifier) {
  --depth_;
  line(" " + std::string(specifier) + ":");
  ++depth_;
}

std::string wrap_list(std::string_view head, const std::vector<std::string>& items,
                      std::string_view tail, int indent, int width) {
  std::string flat(head);
  for (std::size_t i = 0; i < items.size(); ++i) flat += (i == 0 ? "" : ", ") + items[i];
  flat += tail;
  if (indent + static_cast<int>(flat.size()) <= width) return flat;
  // Fill continuation lines, four columns in, as far as the width allows.
  const int continued = indent + 4;
  std::string wrapped(head);
  std::string line;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string piece = items[i] + (i + 1 == items.size() ? std::string(tail) : ",");
    if (line.empty()) {
      line = piece;
    } else if (continued + static_cast<int>(line.size() + 1 + piece.size()) <= width) {
      line += " " + piece;
    } else {
      wrapped += "\n    " + line;
      line = piece;
    }
  }
  return wrapped += "\n    " + line;
}

std::string wrap_choice(const std::string& condition, const std::string& if_true,
                        const std::string& if_false, int indent, int width) {
  const std::string flat = condition + " ? " + if_true + " : " + if_false;
  if (indent + static_cast<int>(flat.size()) <= width) return flat;
  return condition + "\n    ? " + if_true + "\n    : " + if_false;
}

}  // namespace meshswap::plugin
