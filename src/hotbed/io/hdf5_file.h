#pragma once
// A thin, exception-free wrapper over HDF5 (1.10) for results and checkpoints.
//
// Paths are '/'-separated from the root ("/timeseries/time"; a leading '/' is optional).
// Writing a dataset creates the groups above it. Element types and their stored HDF5 types:
// double → float64, int32 → int32, int64 → int64, uint64 → uint64, uint8 → uint8, Vec3 →
// float64 with shape n×3. Reads are strict: the stored type must be the requested one, so a
// checkpoint never silently converts.
//
// Every HDF5 failure comes back as an Error naming the file, the path and HDF5's own reason;
// nothing throws out of this API and HDF5 prints nothing (on a thread that calls this API,
// HDF5's automatic error printer is replaced by one that only records the reason). An
// Hdf5File is not safe to use from two threads at once.

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/core/vec3.h"

namespace H5 {
class H5File;
}  // namespace H5

namespace hotbed::io {

/// Keeps HDF5 from closing, at process exit, files left open: one whose close failed (a full
/// disk) would crash it there. Call first thing in main(), before any other HDF5 call.
void skip_hdf5_cleanup_at_exit();

/// Scalar element types a dataset can hold.
template <typename T>
concept ScalarElement =
    std::same_as<T, double> || std::same_as<T, std::int32_t> || std::same_as<T, std::int64_t> ||
    std::same_as<T, std::uint64_t> || std::same_as<T, std::uint8_t>;

/// Element types a whole dataset can hold: the scalars and Vec3 (stored n×3 float64).
template <typename T>
concept DatasetElement = ScalarElement<T> || std::same_as<T, Vec3>;

/// Attribute value types: string (variable-length UTF-8), float64, int64, uint64.
template <typename T>
concept AttributeValue = std::same_as<T, std::string> || std::same_as<T, double> ||
    std::same_as<T, std::int64_t> || std::same_as<T, std::uint64_t>;

/// How an existing file is opened.
enum class Access { kReadOnly, kReadWrite };

/// An open HDF5 file. Movable, not copyable; closes on destruction.
class Hdf5File {
 public:
  /// Creates `path`, replacing any existing file.
  static Result<Hdf5File> create(const std::filesystem::path& path);
  /// Opens an existing file.
  static Result<Hdf5File> open(const std::filesystem::path& path,
                               Access access = Access::kReadOnly);

  Hdf5File(Hdf5File&& other) noexcept;
  Hdf5File& operator=(Hdf5File&& other) noexcept;
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;
  ~Hdf5File();

  /// The file's path as given to create() or open().
  const std::filesystem::path& path() const { return path_; }
  /// False after close() or once moved from.
  bool is_open() const { return file_ != nullptr; }

  /// Writes everything buffered so far to disk, so the file is readable if the process dies.
  Status flush();
  /// Flushes and closes; later calls return an Error. Closing a closed file is a no-op.
  Status close();

  /// True when a group or dataset exists at `path` ("/" always exists).
  bool exists(std::string_view path) const;
  /// Names of the links in the group at `path`, in name order.
  Result<std::vector<std::string>> children(std::string_view path) const;
  /// Creates the group at `path` and any groups above it; an existing group is kept.
  Status create_group(std::string_view path);

  /// Writes a whole 1-D dataset (Vec3: n×3) at `path`, creating groups above it. An existing
  /// dataset of the same type and shape is overwritten in place, any other is replaced.
  Status write(std::string_view path, std::span<const double> data);
  Status write(std::string_view path, std::span<const std::int32_t> data);
  Status write(std::string_view path, std::span<const std::int64_t> data);
  Status write(std::string_view path, std::span<const std::uint64_t> data);
  Status write(std::string_view path, std::span<const std::uint8_t> data);
  Status write(std::string_view path, std::span<const Vec3> data);

  /// Reads a whole dataset. Scalars: any rank, row-major flattened; Vec3: an n×3 float64
  /// dataset. The stored type must be T's.
  template <DatasetElement T>
  Result<std::vector<T>> read(std::string_view path) const;

  /// The dimensions of the dataset at `path` (e.g. {frames, bins}).
  Result<std::vector<std::uint64_t>> dimensions(std::string_view path) const;
  /// The stored element type of the dataset at `path`: "float64", "int32", "int64",
  /// "uint64", "uint8", … (Vec3 data reads as "float64").
  Result<std::string> element_type(std::string_view path) const;

  /// Removes the group or dataset at `path` (a group with everything below it).
  Status remove(std::string_view path);

  /// Appends one value to the extendable 1-D dataset at `path`, creating it (chunked,
  /// unlimited) on first use. An existing dataset must be extendable, 1-D and of type T.
  template <ScalarElement T>
  Status append(std::string_view path, T value);

  /// Appends one row to the extendable 2-D dataset (rows × width) at `path`, creating it with
  /// width row.size() ≥ 1 on first use. Later rows must have the same width.
  template <ScalarElement T>
  Status append_row(std::string_view path, std::span<const T> row);
  template <ScalarElement T>
  Status append_row(std::string_view path, const std::vector<T>& row) {
    return append_row(path, std::span<const T>(row));
  }

  /// Shrinks the extendable dataset at `path` to its first `rows` rows (values for 1-D).
  /// Growing is an Error: rows appear only by appending.
  Status truncate(std::string_view path, std::uint64_t rows);

  /// Sets attribute `name` on the group or dataset at `object` ("/" is the root), replacing
  /// any attribute of that name.
  Status set_attribute(std::string_view object, std::string_view name, std::string_view value);
  Status set_attribute(std::string_view object, std::string_view name, double value);
  Status set_attribute(std::string_view object, std::string_view name, std::int64_t value);
  Status set_attribute(std::string_view object, std::string_view name, std::uint64_t value);
  /// Other integers: signed ones are stored as int64, unsigned ones as uint64.
  template <std::integral I>
  Status set_attribute(std::string_view object, std::string_view name, I value) {
    if constexpr (std::is_signed_v<I>) {
      return set_attribute(object, name, static_cast<std::int64_t>(value));
    } else {
      return set_attribute(object, name, static_cast<std::uint64_t>(value));
    }
  }

  /// True when the object at `object` exists and has attribute `name`.
  bool has_attribute(std::string_view object, std::string_view name) const;

  /// Reads attribute `name` of the object at `object`. std::string reads fixed- and
  /// variable-length strings; double reads any float; int64 and uint64 read integers of
  /// that signedness.
  template <AttributeValue T>
  Result<T> read_attribute(std::string_view object, std::string_view name) const;

 private:
  Hdf5File(std::filesystem::path path, std::unique_ptr<H5::H5File> file);

  template <DatasetElement T>
  Status write_any(std::string_view path, std::span<const T> data);
  template <ScalarElement T>
  Status append_values(std::string_view path, const T* values, std::size_t width, int rank);
  template <typename T>
  Status set_attribute_any(std::string_view object, std::string_view name, const T& value);

  std::filesystem::path path_;
  std::unique_ptr<H5::H5File> file_;
};

}  // namespace hotbed::io
