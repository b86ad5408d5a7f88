#pragma once
/// @file
/// Definitions of `vtk_surface.hpp` (the compiled-once form: src/aero_panel_mesh.cpp; see core/config.hpp).

#include "storesep/io/output/vtk_surface.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include "storesep/io/output/output_directory.hpp"

namespace storesep::io::output {

namespace detail_vtk {

inline bool name_ok(const std::string& n) {
  if (n.empty() || n == "component" || n == "wake") return false;
  for (char ch : n)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.' || ch == '-')) return false;
  return true;
}

/// Writes `text` to `file` through `<file>.tmp-<pid>`, fsync, rename.
inline void write_atomically(const std::filesystem::path& file, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path tmp = file.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw output_write_error("cannot create " + tmp.string());
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw output_write_error("error writing " + tmp.string());
    }
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  const int rc = fd < 0 ? -1 : ::fsync(fd);
  const int why = errno;
  if (fd >= 0) ::close(fd);
  std::error_code ec;
  if (rc != 0) {
    fs::remove(tmp, ec);
    throw output_write_error("cannot flush " + tmp.string() + ": " + std::generic_category().message(why));
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    throw output_write_error("cannot rename " + tmp.string() + " to " + file.string() + ": " + ec.message());
  }
}

}  // namespace detail_vtk

STORESEP_DECL void write_vtk_surface(const std::filesystem::path& file, const aero::panel::surface_mesh& mesh,
                                     const std::vector<vtk_cell_field>& fields, const std::vector<vtk_quad>& wake) {
  const std::string ext = file.extension().string();
  require(ext == ".vtk" || ext == ".vtp", "file", file.string(), "a file name ending in .vtk or .vtp");
  const std::size_t np = mesh.panels.size(), nw = wake.size(), nc = np + nw;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const auto& f = fields[i];
    const std::string key = "fields[" + std::to_string(i) + "]";
    require(detail_vtk::name_ok(f.name), key + ".name", "\"" + f.name + "\"",
            "a name of letters, digits, _ . - other than \"component\" and \"wake\"");
    require(f.components == 1 || f.components == 3, key + ".components", f.components, "1 or 3");
    const std::size_t k = static_cast<std::size_t>(f.components);
    require(f.values.size() == k * np || f.values.size() == k * nc, key + ".values", f.values.size(),
            std::to_string(k * np) + " (per panel) or " + std::to_string(k * nc) + " (per panel and wake quad)");
    for (std::size_t j = 0; j < f.values.size(); ++j)
      require(std::isfinite(f.values[j]), key + ".values[" + std::to_string(j) + "]", f.values[j], "a finite value");
  }
  for (std::size_t w = 0; w < nw; ++w)
    for (const auto& v : wake[w])
      require(v.allFinite(), "wake[" + std::to_string(w) + "]", v.transpose(), "finite corners [m]");

  std::vector<int> component(nc, -1);
  for (std::size_t c = 0; c < mesh.components.size(); ++c)
    for (int i = 0; i < mesh.components[c].panel_count; ++i)
      component[static_cast<std::size_t>(mesh.components[c].first_panel + i)] = static_cast<int>(c);
  const auto value = [&](const vtk_cell_field& f, std::size_t cell, std::size_t k) {
    const std::size_t n = static_cast<std::size_t>(f.components);
    return cell < f.values.size() / n ? f.values[n * cell + k] : 0.0;
  };
  const std::size_t nv = mesh.vertices.size() + 4 * nw;
  std::ostringstream os;
  os.precision(17);
  const auto points = [&](const char* sep_end) {
    for (const auto& v : mesh.vertices) os << v.x() << ' ' << v.y() << ' ' << v.z() << sep_end;
    for (const auto& q : wake)
      for (const auto& v : q) os << v.x() << ' ' << v.y() << ' ' << v.z() << sep_end;
  };
  const auto corners = [&](std::size_t cell) {
    std::vector<std::size_t> c;
    if (cell < np) {
      for (int v : mesh.panels[cell])
        if (v >= 0) c.push_back(static_cast<std::size_t>(v));
    } else {
      const std::size_t base = mesh.vertices.size() + 4 * (cell - np);
      for (std::size_t k = 0; k < 4; ++k) c.push_back(base + k);
    }
    return c;
  };
  if (ext == ".vtk") {
    os << "# vtk DataFile Version 3.0\nstoresep panel mesh\nASCII\nDATASET POLYDATA\n";
    os << "POINTS " << nv << " double\n";
    points("\n");
    std::size_t size = 0;
    for (std::size_t c = 0; c < nc; ++c) size += 1 + corners(c).size();
    os << "POLYGONS " << nc << ' ' << size << '\n';
    for (std::size_t c = 0; c < nc; ++c) {
      const auto v = corners(c);
      os << v.size();
      for (std::size_t i : v) os << ' ' << i;
      os << '\n';
    }
    os << "CELL_DATA " << nc << '\n';
    os << "SCALARS component int 1\nLOOKUP_TABLE default\n";
    for (std::size_t c = 0; c < nc; ++c) os << component[c] << '\n';
    os << "SCALARS wake int 1\nLOOKUP_TABLE default\n";
    for (std::size_t c = 0; c < nc; ++c) os << (c >= np ? 1 : 0) << '\n';
    for (const auto& f : fields) {
      if (f.components == 1) {
        os << "SCALARS " << f.name << " double 1\nLOOKUP_TABLE default\n";
        for (std::size_t c = 0; c < nc; ++c) os << value(f, c, 0) << '\n';
      } else {
        os << "VECTORS " << f.name << " double\n";
        for (std::size_t c = 0; c < nc; ++c) os << value(f, c, 0) << ' ' << value(f, c, 1) << ' ' << value(f, c, 2) << '\n';
      }
    }
  } else {
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       << "<PolyData>\n<Piece NumberOfPoints=\"" << nv << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" "
       << "NumberOfStrips=\"0\" NumberOfPolys=\"" << nc << "\">\n";
    os << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    points("\n");
    os << "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    std::vector<std::size_t> offsets;
    std::size_t off = 0;
    for (std::size_t c = 0; c < nc; ++c) {
      const auto v = corners(c);
      for (std::size_t i = 0; i < v.size(); ++i) os << v[i] << (i + 1 < v.size() ? ' ' : '\n');
      off += v.size();
      offsets.push_back(off);
    }
    os << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (std::size_t o : offsets) os << o << '\n';
    os << "</DataArray>\n</Polys>\n<CellData Scalars=\"component\">\n";
    os << "<DataArray type=\"Int32\" Name=\"component\" format=\"ascii\">\n";
    for (std::size_t c = 0; c < nc; ++c) os << component[c] << '\n';
    os << "</DataArray>\n<DataArray type=\"Int32\" Name=\"wake\" format=\"ascii\">\n";
    for (std::size_t c = 0; c < nc; ++c) os << (c >= np ? 1 : 0) << '\n';
    os << "</DataArray>\n";
    for (const auto& f : fields) {
      os << "<DataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\"" << f.components
         << "\" format=\"ascii\">\n";
      for (std::size_t c = 0; c < nc; ++c) {
        for (int k = 0; k < f.components; ++k)
          os << value(f, c, static_cast<std::size_t>(k)) << (k + 1 < f.components ? ' ' : '\n');
      }
      os << "</DataArray>\n";
    }
    os << "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  }
  detail_vtk::write_atomically(file, os.str());
}

}  // namespace storesep::io::output
