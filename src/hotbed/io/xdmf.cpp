#include "hotbed/io/xdmf.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

namespace hotbed::io {
namespace {

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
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
      default:
        out += c;
    }
  }
  return out;
}

// Shortest text that reads back as the same double.
std::string exact(double value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof(text), value).ptr;
  return std::string(text, end);
}

struct Field {
  const char* name;
  const char* attribute_type;  // nullptr: the geometry
  bool vector;
  const char* number_type;
  int precision;
};

constexpr Field kFields[] = {
    {"position", nullptr, true, "Float", 8}, {"velocity", "Vector", true, "Float", 8},
    {"radius", "Scalar", false, "Float", 8}, {"temperature", "Scalar", false, "Float", 8},
    {"body", "Scalar", false, "Int", 4},
};

void data_item(std::string& out, const Field& field, std::uint64_t n, const std::string& h5,
               const std::string& group) {
  const std::string dims = std::to_string(n) + (field.vector ? " 3" : "");
  out += "          <DataItem Dimensions=\"" + dims + "\" NumberType=\"" + field.number_type +
         "\" Precision=\"" + std::to_string(field.precision) + "\" Format=\"HDF\">" + h5 + ":" +
         group + "/" + field.name + "</DataItem>\n";
}

// Node coordinates 0, h, 2h, … of `cells` cells of size `length`/cells, as XML text.
std::string coordinates(int cells, double length) {
  std::string text;
  for (int k = 0; k <= cells; ++k) {
    if (k > 0) text += ' ';
    text += exact(length * k / cells);
  }
  return text;
}

void gas_grid(std::string& out, const XdmfSnapshot& snapshot, const std::string& h5) {
  const XdmfGasGrid& g = snapshot.gas;
  const std::string group = snapshot_group(snapshot.index) + "/gas";
  const std::string cells = std::to_string(static_cast<long long>(g.nx) * g.ny * g.nz);
  out += "      <Grid Name=\"gas_" + group.substr(11, 6) + "\" GridType=\"Uniform\">\n";
  out += "        <Time Value=\"" + exact(snapshot.time_s) + "\"/>\n";
  out += "        <Topology TopologyType=\"3DRectMesh\" Dimensions=\"" + std::to_string(g.nz + 1) +
         " " + std::to_string(g.ny + 1) + " " + std::to_string(g.nx + 1) + "\"/>\n";
  out += "        <Geometry GeometryType=\"VXVYVZ\">\n";
  const auto axis = [&](int n, double length) {
    out += "          <DataItem Dimensions=\"" + std::to_string(n + 1) +
           "\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">" + coordinates(n, length) +
           "</DataItem>\n";
  };
  axis(g.nx, g.width);
  axis(g.ny, g.thickness);
  axis(g.nz, g.height);
  out += "        </Geometry>\n";
  struct GasField {
    const char* name;
    bool vector;
  };
  for (const GasField field :
       {GasField{"voidage", false}, GasField{"pressure", false}, GasField{"gas_temperature", false},
        GasField{"gas_velocity", true}}) {
    out += "        <Attribute Name=\"" + std::string(field.name) + "\" AttributeType=\"" +
           (field.vector ? "Vector" : "Scalar") + "\" Center=\"Cell\">\n";
    out += "          <DataItem Dimensions=\"" + cells + (field.vector ? " 3" : "") +
           "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + h5 + ":" + group + "/" +
           field.name + "</DataItem>\n";
    out += "        </Attribute>\n";
  }
  out += "      </Grid>\n";
}

}  // namespace

std::string snapshot_group(int index) {
  char text[32];
  std::snprintf(text, sizeof(text), "/snapshots/%06d", index);
  return text;
}

std::string results_xdmf(std::span<const XdmfSnapshot> snapshots, std::string_view h5_name) {
  const std::string h5 = xml_escape(h5_name);
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
  out += "<Xdmf Version=\"3.0\">\n";
  out += "  <Domain>\n";
  out += "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& snapshot : snapshots) {
    if (snapshot.particles == 0) continue;
    const std::string group = snapshot_group(snapshot.index);
    const std::string n = std::to_string(snapshot.particles);
    out +=
        "      <Grid Name=\"" + group.substr(group.rfind('/') + 1) + "\" GridType=\"Uniform\">\n";
    out += "        <Time Value=\"" + exact(snapshot.time_s) + "\"/>\n";
    out += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n +
           "\" NodesPerElement=\"1\"/>\n";
    for (const Field& field : kFields) {
      if (field.attribute_type == nullptr) {
        out += "        <Geometry GeometryType=\"XYZ\">\n";
        data_item(out, field, snapshot.particles, h5, group);
        out += "        </Geometry>\n";
      } else {
        out += "        <Attribute Name=\"" + std::string(field.name) + "\" AttributeType=\"" +
               field.attribute_type + "\" Center=\"Node\">\n";
        data_item(out, field, snapshot.particles, h5, group);
        out += "        </Attribute>\n";
      }
    }
    out += "      </Grid>\n";
  }
  out += "    </Grid>\n";
  const bool any_gas = std::any_of(snapshots.begin(), snapshots.end(),
                                   [](const XdmfSnapshot& s) { return s.gas.nx > 0; });
  if (any_gas) {
    out += "    <Grid Name=\"gas\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& snapshot : snapshots)
      if (snapshot.gas.nx > 0) gas_grid(out, snapshot, h5);
    out += "    </Grid>\n";
  }
  out += "  </Domain>\n";
  out += "</Xdmf>\n";
  return out;
}

Status write_text_atomically(const std::filesystem::path& path, std::string_view text) {
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) {
      return Error{path.string() + ": cannot open " + temporary.filename().string() +
                       " for writing: " + std::strerror(errno),
                   {}};
    }
    file.write(text.data(), static_cast<std::streamsize>(text.size()));
    file.flush();
    if (!file) {
      return Error{path.string() + ": cannot write " + temporary.filename().string() + ": " +
                       std::strerror(errno),
                   {}};
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    std::filesystem::remove(temporary, ec);
    return Error{path.string() + ": cannot replace: " + reason, {}};
  }
  return {};
}

}  // namespace hotbed::io
