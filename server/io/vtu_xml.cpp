// parse_vtu_xml: the elements of vtu_document.hpp, found by expat.
//
// The raw appended section is not XML: after <AppendedData encoding="raw">_ come the arrays'
// bytes as they are in memory, where any byte may stand ('<', '&', NUL, invalid UTF-8), and
// expat would refuse them or take them for markup. So expat never sees them: it is given the
// file up to the end of the <AppendedData ...> start tag, and then the file from its last
// "</AppendedData>" on (the real closing tag: the raw bytes come before it, so the last one
// is it), which closes the element and the document as the file itself does; the bytes are
// the view from just past the '_' to that closing tag. The first "<AppendedData" in the file
// is taken for the element: a comment holding those letters before it cuts the XML short,
// which expat then refuses.
//
// Expat is C: no exception may cross it. A handler that finds a fault records it and stops
// the parser; the fault is thrown once XML_Parse has returned.
#include <expat.h>

#include <algorithm>
#include <initializer_list>
#include <limits>
#include <string>

#include "io/mesh_file_error.hpp"
#include "io/text_format.hpp"
#include "io/vtu_document.hpp"

namespace meshswap::io::detail {

std::string VtuDataArray::label() const {
  return "the DataArray '" + excerpt(name) + "' of <" + section + "> (line " + std::to_string(line) + ")";
}

namespace {

/// The file cut where expat must stop, and what it is given after the cut.
struct VtuXmlPart {
  std::string_view xml;        ///< the file's bytes expat reads
  std::string_view tail;       ///< the file's bytes given to expat after them
  bool has_appended = false;
  std::string_view appended;   ///< the appended section's bytes, after its '_'
};

VtuXmlPart split_at_appended(std::string_view bytes, const std::filesystem::path& file) {
  const auto at = bytes.find("<AppendedData");
  if (at == std::string_view::npos) return {bytes, {}, false, {}};
  const auto tag_end = bytes.find('>', at);
  if (tag_end == std::string_view::npos) throw MeshFileError(file, "truncated: the file ends inside the <AppendedData> tag");
  if (bytes[tag_end - 1] == '/') return {bytes, {}, true, {}};  // <AppendedData .../>: no data, all XML
  auto underscore = tag_end + 1;
  while (underscore < bytes.size() && (bytes[underscore] == ' ' || bytes[underscore] == '\n' ||
                                       bytes[underscore] == '\r' || bytes[underscore] == '\t'))
    ++underscore;
  if (underscore >= bytes.size() || bytes[underscore] != '_')
    throw MeshFileError(file, "the <AppendedData> section does not start with '_' (VTK's mark before the data)");
  const auto end = bytes.rfind("</AppendedData>");
  if (end == std::string_view::npos || end <= underscore)
    throw MeshFileError(file, "truncated: the appended data has no closing </AppendedData>");
  return {bytes.substr(0, tag_end + 1), bytes.substr(end), true, bytes.substr(underscore + 1, end - underscore - 1)};
}

/// The value of attribute `name` in expat's list (name, value, name, value, ..., null); "" if absent.
std::string attribute(const XML_Char** attributes, std::string_view name) {
  for (const XML_Char** a = attributes; *a; a += 2)
    if (name == a[0]) return a[1];
  return {};
}

class VtuXmlParser {
 public:
  explicit VtuXmlParser(const std::filesystem::path& file) : file_(file), parser_(XML_ParserCreate(nullptr)) {
    if (!parser_) throw std::bad_alloc();
    XML_SetUserData(parser_, this);
    XML_SetElementHandler(parser_, &VtuXmlParser::on_start, &VtuXmlParser::on_end);
    XML_SetCharacterDataHandler(parser_, &VtuXmlParser::on_text);
    XML_SetStartDoctypeDeclHandler(parser_, &VtuXmlParser::on_doctype);
  }
  ~VtuXmlParser() { XML_ParserFree(parser_); }
  VtuXmlParser(const VtuXmlParser&) = delete;
  VtuXmlParser& operator=(const VtuXmlParser&) = delete;

  VtuDocument run(std::string_view bytes) {
    const VtuXmlPart part = split_at_appended(bytes, file_);
    feed(part.xml, false);
    feed(part.tail, true);
    out_.has_appended = part.has_appended;
    out_.appended = part.appended;
    return std::move(out_);
  }

 private:
  /// Gives expat `text` (in pieces of at most 1 GiB: its length is an int).
  void feed(std::string_view text, bool last) {
    constexpr std::size_t kPiece = std::size_t{1} << 30;
    do {
      const std::size_t n = std::min(text.size(), kPiece);
      const bool final_piece = last && n == text.size();
      if (XML_Parse(parser_, text.data(), static_cast<int>(n), final_piece) != XML_STATUS_OK) fail_parse();
      text.remove_prefix(n);
    } while (!text.empty());
  }

  [[noreturn]] void fail_parse() {
    if (!fault_.empty()) throw MeshFileError(file_, fault_);
    throw MeshFileError(file_, "not well-formed XML at line " + std::to_string(XML_GetCurrentLineNumber(parser_)) +
                                   ", column " + std::to_string(XML_GetCurrentColumnNumber(parser_)) + ": " +
                                   XML_ErrorString(XML_GetErrorCode(parser_)));
  }

  /// Records the fault and stops expat (thrown by fail_parse once XML_Parse returns).
  void stop(std::string reason) {
    if (fault_.empty()) fault_ = std::move(reason);
    XML_StopParser(parser_, XML_FALSE);
  }

  std::size_t line() const { return static_cast<std::size_t>(XML_GetCurrentLineNumber(parser_)); }

  /// The open elements are exactly `names`, outermost first.
  bool open_are(std::initializer_list<std::string_view> names) const {
    return std::equal(open_.begin(), open_.end(), names.begin(), names.end());
  }

  void start(std::string_view name, const XML_Char** attributes) {
    if (open_.empty() && name != "VTKFile") {
      stop("not a VTK XML file: its root element is <" + excerpt(name) + ">, not <VTKFile>");
    } else if (open_.empty()) {
      out_.type = attribute(attributes, "type");
      out_.byte_order = attribute(attributes, "byte_order");
      out_.header_type = attribute(attributes, "header_type");
      out_.compressor = attribute(attributes, "compressor");
    } else if (name == "Piece" && open_are({"VTKFile", "UnstructuredGrid"})) {
      VtuPiece& piece = out_.pieces.emplace_back();
      piece.points = attribute(attributes, "NumberOfPoints");
      piece.cells = attribute(attributes, "NumberOfCells");
      piece.line = line();
    } else if (open_are({"VTKFile", "UnstructuredGrid", "Piece"})) {
      if (name == "Points") out_.pieces.back().has_points = true;
      if (name == "Cells") out_.pieces.back().has_cells = true;
    } else if (name == "DataArray" && open_.size() == 4 && open_are({"VTKFile", "UnstructuredGrid", "Piece", open_[3]})) {
      data_array(open_[3], attributes);
    } else if (name == "AppendedData" && open_are({"VTKFile"})) {
      out_.appended_encoding = attribute(attributes, "encoding");
    }
    open_.emplace_back(name);
  }

  /// A DataArray in section `section` of the last Piece: kept for Points, Cells and CellData.
  void data_array(const std::string& section, const XML_Char** attributes) {
    VtuPiece& piece = out_.pieces.back();
    std::vector<VtuDataArray>* list = section == "Points"     ? &piece.point_arrays
                                      : section == "Cells"    ? &piece.cell_arrays
                                      : section == "CellData" ? &piece.cell_data
                                                              : nullptr;
    if (!list) return;
    VtuDataArray& a = list->emplace_back();
    a.name = attribute(attributes, "Name");
    a.type = attribute(attributes, "type");
    a.format = attribute(attributes, "format");
    a.components = attribute(attributes, "NumberOfComponents");
    a.tuples = attribute(attributes, "NumberOfTuples");
    a.offset = attribute(attributes, "offset");
    a.section = section;
    a.line = line();
    text_ = &a.text;
    text_depth_ = open_.size() + 1;
  }

  void end() {
    if (open_.empty()) return;  // after a stop, expat may still close what it had opened
    open_.pop_back();
    if (open_.size() < text_depth_) text_ = nullptr, text_depth_ = 0;
  }

  /// Text directly inside a kept DataArray (not inside an element within it, such as VTK 9's
  /// <InformationKey>).
  void text(std::string_view s) {
    if (text_ && open_.size() == text_depth_) text_->append(s);
  }

  static void on_start(void* self, const XML_Char* name, const XML_Char** attributes) {
    static_cast<VtuXmlParser*>(self)->start(name, attributes);
  }
  static void on_end(void* self, const XML_Char*) { static_cast<VtuXmlParser*>(self)->end(); }
  static void on_text(void* self, const XML_Char* s, int n) {
    static_cast<VtuXmlParser*>(self)->text(std::string_view(s, static_cast<std::size_t>(n)));
  }
  static void on_doctype(void* self, const XML_Char*, const XML_Char*, const XML_Char*, int) {
    static_cast<VtuXmlParser*>(self)->stop("a DOCTYPE declaration, which a VTK XML file does not have");
  }

  const std::filesystem::path& file_;
  XML_Parser parser_;
  VtuDocument out_;
  std::vector<std::string> open_;  ///< the open elements, outermost first
  std::string* text_ = nullptr;    ///< the kept DataArray's text, while it is open
  std::size_t text_depth_ = 0;     ///< open_.size() inside it
  std::string fault_;
};

}  // namespace

VtuDocument parse_vtu_xml(std::string_view bytes, const std::filesystem::path& file) {
  return VtuXmlParser(file).run(bytes);
}

}  // namespace meshswap::io::detail
