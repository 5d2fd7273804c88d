#include "core/io/xdmf.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/io/hdf5_file.hpp"

namespace tonerdem::io {
namespace {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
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
  return out;
}

std::string group_path(const std::string& group) {
  std::string g = group.empty() || group.front() != '/' ? "/" + group : group;
  while (g.size() > 1 && g.back() == '/') g.pop_back();
  return g;
}

void check_field(const std::string& name, const std::string& group) {
  if (name.empty() || name.find('/') != std::string::npos) {
    throw std::invalid_argument("XDMF: bad field name '" + name + "' in snapshot " + group);
  }
}

// One <DataItem> referencing h5:/group/name with the given dimensions and number type.
void data_item(std::ostream& out, const std::string& h5, const std::string& group,
               const std::string& name, const std::string& dims, XdmfNumber type) {
  const char* number = "Float";
  int precision = 8;
  if (type == XdmfNumber::Int64) number = "Int";
  if (type == XdmfNumber::UInt32) {
    number = "UInt";
    precision = 4;
  }
  out << "          <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << number
      << "\" Precision=\"" << precision << "\" Format=\"HDF\">"
      << xml_escape(h5 + ":" + (group == "/" ? "" : group) + "/" + name) << "</DataItem>\n";
}

std::string format_time(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", t);
  return buffer;
}

}  // namespace

void write_particle_xdmf(const std::string& xmf_path, const std::string& h5_file_name,
                         const std::vector<XdmfSnapshot>& snapshots) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      << "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfSnapshot& s : snapshots) {
    const std::string g = group_path(s.group);
    if (!std::isfinite(s.time)) throw std::invalid_argument("XDMF: non-finite time in " + g);
    if (!s.scalar_types.empty() && s.scalar_types.size() != s.scalar_fields.size()) {
      throw std::invalid_argument("XDMF: scalar_types must be empty or match scalar_fields in " +
                                  g);
    }
    const std::string n = std::to_string(s.count);
    out << "      <Grid Name=\"" << xml_escape(g) << "\" GridType=\"Uniform\">\n"
        << "        <Time Value=\"" << format_time(s.time) << "\"/>\n"
        << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
        << "\" NodesPerElement=\"1\"/>\n"
        << "        <Geometry GeometryType=\"XYZ\">\n";
    data_item(out, h5_file_name, g, "position", n + " 3", XdmfNumber::Float64);
    out << "        </Geometry>\n";
    for (std::size_t i = 0; i < s.scalar_fields.size(); ++i) {
      const std::string& name = s.scalar_fields[i];
      check_field(name, g);
      out << "        <Attribute Name=\"" << xml_escape(name)
          << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
      data_item(out, h5_file_name, g, name, n,
                s.scalar_types.empty() ? XdmfNumber::Float64 : s.scalar_types[i]);
      out << "        </Attribute>\n";
    }
    for (const std::string& name : s.vector_fields) {
      check_field(name, g);
      out << "        <Attribute Name=\"" << xml_escape(name)
          << "\" AttributeType=\"Vector\" Center=\"Node\">\n";
      data_item(out, h5_file_name, g, name, n + " 3", XdmfNumber::Float64);
      out << "        </Attribute>\n";
    }
    out << "      </Grid>\n";
  }
  out << "    </Grid>\n  </Domain>\n</Xdmf>\n";

  const std::string partial = xmf_path + ".partial";
  {
    std::ofstream file(partial, std::ios::binary | std::ios::trunc);
    if (!file) throw std::runtime_error("XDMF: cannot create '" + partial + "'");
    file << out.str();
    file.close();
    if (!file) throw std::runtime_error("XDMF: cannot write '" + partial + "'");
  }
  durable_rename(partial, xmf_path);
}

}  // namespace tonerdem::io
