#include "io/text_file.hpp"

#include "io/output_file.hpp"

namespace meshswap::io {

void write_text_file(const std::filesystem::path& file, std::string_view text) {
  detail::OutputFile out(file);
  out.put(text);
  out.commit();
}

}  // namespace meshswap::io
