#include "sph/io/pvd_writer.h"

#include <bit>

#include "sph/io/atomic_file.h"
#include "sph/io/number_format.h"

namespace floatsph {
namespace {

void append_xml_attribute_text(std::string& out, std::string_view s) {
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
}

}  // namespace

void PvdCollection::add(double time, std::string relative_file) {
  entries_.push_back({time, std::move(relative_file)});
  write();
}

std::string PvdCollection::to_string() const {
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"";
  out += std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
  out += "\">\n  <Collection>\n";
  for (const auto& e : entries_) {
    out += "    <DataSet timestep=\"";
    append_double(out, e.time);
    out += "\" group=\"\" part=\"0\" file=\"";
    append_xml_attribute_text(out, e.file);
    out += "\"/>\n";
  }
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

void PvdCollection::write() const {
  write_file_atomically(path_, to_string());
}

}  // namespace floatsph
