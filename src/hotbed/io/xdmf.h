#pragma once
// XDMF index of the snapshots in results.h5, so ParaView opens them as a time series: the
// particles, and in a case with gas the gas fields on the grid.
//
// The document is XDMF 3 (also read by ParaView's XDMF 2 reader): one temporal collection
// Grid holding one uniform Grid per snapshot, Polyvertex topology (one vertex per sphere),
// XYZ geometry from /snapshots/NNNNNN/position and node attributes velocity (Vector), radius,
// temperature and body (Scalar). Heavy data stays in the HDF5 file, named relative to the
// .xmf file (Xdmf: http://www.xdmf.org/index.php/XDMF_Model_and_Format). ParaView 5.11's
// "XDMF Reader" makes one vertex cell per sphere; its Xdmf3 readers load the points and arrays
// without cells, which the Point Gaussian representation and the Glyph filter show.
//
// The gas is a second temporal collection: one 3DRectMesh per snapshot (nx × ny × nz cells,
// node coordinates given per axis, VXVYVZ, so no axis order is left to the reader; Dimensions
// are the node counts slowest first, nz+1 ny+1 nx+1) with the cell attributes voidage,
// pressure, gas_temperature (Scalar) and gas_velocity (Vector) from /snapshots/NNNNNN/gas/,
// stored x fastest, z slowest (index i + nx (j + ny k)).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "hotbed/core/error.h"

namespace hotbed::io {

/// The gas grid of a snapshot; nx = 0: the snapshot has no gas fields.
struct XdmfGasGrid {
  int nx = 0, nz = 0;
  double width = 0.0, thickness = 0.0, height = 0.0;  ///< [m]
  int ny = 1;
};

/// What the index needs to know about one snapshot.
struct XdmfSnapshot {
  int index = 0;                ///< snapshot number, 0 … 999999
  double time_s = 0.0;          ///< simulated time [s]
  std::uint64_t particles = 0;  ///< spheres in the snapshot
  XdmfGasGrid gas = {};
};

/// "/snapshots/NNNNNN" (six digits, zero padded) for snapshot `index`.
std::string snapshot_group(int index);

/// The XDMF document for `snapshots` (in the order given), whose datasets live in the HDF5
/// file `h5_name`, relative to the document. Snapshots without particles are left out of the
/// particle collection: they have nothing to show, and zero-sized DataItems are best kept away
/// from the readers. The gas collection is there when a snapshot has gas fields.
std::string results_xdmf(std::span<const XdmfSnapshot> snapshots, std::string_view h5_name);

/// Writes `text` to `path` through a temporary file and a rename, so a reader never sees a
/// half-written file.
Status write_text_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace hotbed::io
