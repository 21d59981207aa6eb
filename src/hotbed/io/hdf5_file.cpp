#include "hotbed/io/hdf5_file.h"

#include <H5Cpp.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace hotbed::io {
namespace {

namespace fs = std::filesystem;

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");

constexpr hsize_t kChunk1d = 512;             // values per chunk of a 1-D extendable dataset
constexpr hsize_t kChunkTargetValues = 8192;  // about 64 KiB of 8-byte values per 2-D chunk
constexpr hsize_t kMaxChunkRows = 1024;

// A failure found by this wrapper itself; the guard turns it into an Error like HDF5's own.
class IoFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The innermost reason of the last failed HDF5 call on this thread. HDF5's automatic error
// handler fills it instead of printing, because the C++ exceptions only name the API call
// and the stack is cleared again before a catch block runs.
thread_local std::string t_last_reason;

herr_t take_innermost(unsigned /*depth*/, const H5E_error2_t* err, void* data) {
  auto* reason = static_cast<std::string*>(data);
  if (!reason->empty()) return 0;
  if (err->desc != nullptr && err->desc[0] != '\0') {
    *reason = err->desc;
  } else {
    char text[256] = {};
    if (H5Eget_msg(err->min_num, nullptr, text, sizeof(text)) > 0) *reason = text;
  }
  return 0;
}

herr_t record_error(hid_t stack, void* /*client_data*/) {
  std::string reason;
  H5Ewalk2(stack, H5E_WALK_UPWARD, take_innermost, &reason);
  t_last_reason = std::move(reason);
  return 0;
}

// The handler is per thread in a thread-safe HDF5 build, so set it on every entry.
void quiet_hdf5() {
  H5Eset_auto2(H5E_DEFAULT, record_error, nullptr);
  t_last_reason.clear();
}

std::vector<std::string> split_path(std::string_view path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find('/', start);
    if (end == std::string_view::npos) end = path.size();
    if (end > start) parts.emplace_back(path.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

std::string join_path(const std::vector<std::string>& parts) {
  if (parts.empty()) return "/";
  std::string s;
  for (const auto& p : parts) s += "/" + p;
  return s;
}

std::string display_path(std::string_view path) { return join_path(split_path(path)); }

// The path of the first `count` parts.
std::string prefix_path(const std::vector<std::string>& parts, std::size_t count) {
  return join_path(std::vector<std::string>(parts.begin(), parts.begin() + count));
}

Error make_error(const fs::path& file, std::string_view path, std::string_view what,
                 std::string_view reason) {
  std::string message = file.string();
  if (!path.empty()) message += ":" + std::string(path);
  message += ": ";
  message += what;
  if (!reason.empty()) message += ": " + std::string(reason);
  return Error{std::move(message), {}};
}

// Runs `body` and turns every exception into an Error naming the file and path.
template <typename F>
auto guard(const fs::path& file, std::string_view path, std::string_view what, F&& body)
    -> decltype(body()) {
  quiet_hdf5();
  try {
    return body();
  } catch (const IoFailure& e) {
    return make_error(file, path, what, e.what());
  } catch (const H5::Exception& e) {
    const std::string reason = t_last_reason.empty() ? e.getDetailMsg() : t_last_reason;
    return make_error(file, path, what, reason);
  } catch (const std::exception& e) {
    return make_error(file, path, what, e.what());
  } catch (...) {
    return make_error(file, path, what, "unknown failure");
  }
}

void check_names(const std::vector<std::string>& parts) {
  for (const auto& p : parts) {
    if (p == "." || p == "..") throw IoFailure("path component '" + p + "' is not allowed");
  }
}

template <typename T>
const H5::PredType& memory_type() {
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, Vec3>) {
    return H5::PredType::NATIVE_DOUBLE;
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    return H5::PredType::NATIVE_INT32;
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    return H5::PredType::NATIVE_INT64;
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    return H5::PredType::NATIVE_UINT64;
  } else {
    static_assert(std::is_same_v<T, std::uint8_t>);
    return H5::PredType::NATIVE_UINT8;
  }
}

template <typename T>
const H5::PredType& stored_type() {
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, Vec3>) {
    return H5::PredType::IEEE_F64LE;
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    return H5::PredType::STD_I32LE;
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    return H5::PredType::STD_I64LE;
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    return H5::PredType::STD_U64LE;
  } else {
    static_assert(std::is_same_v<T, std::uint8_t>);
    return H5::PredType::STD_U8LE;
  }
}

template <typename T>
std::string type_name() {
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, Vec3>) {
    return "float64";
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    return "int32";
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    return "int64";
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    return "uint64";
  } else {
    static_assert(std::is_same_v<T, std::uint8_t>);
    return "uint8";
  }
}

// A short name for a stored type ("float64", "int32", "string", ...), for checks and errors.
std::string describe(const H5::DataType& type) {
  const std::string bits = std::to_string(8 * type.getSize());
  switch (type.getClass()) {
    case H5T_FLOAT:
      return "float" + bits;
    case H5T_INTEGER:
      return (H5Tget_sign(type.getId()) == H5T_SGN_NONE ? "uint" : "int") + bits;
    case H5T_STRING:
      return "string";
    case H5T_COMPOUND:
      return "compound";
    default:
      return "HDF5 type class " + std::to_string(static_cast<int>(type.getClass()));
  }
}

std::vector<hsize_t> extent(const H5::DataSpace& space) {
  const int rank = space.getSimpleExtentNdims();
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) space.getSimpleExtentDims(dims.data());
  return dims;
}

std::vector<hsize_t> max_extent(const H5::DataSpace& space) {
  const int rank = space.getSimpleExtentNdims();
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  std::vector<hsize_t> maxdims(dims.size());
  if (rank > 0) space.getSimpleExtentDims(dims.data(), maxdims.data());
  return maxdims;
}

std::string shape_text(const std::vector<hsize_t>& dims) {
  std::string s = "(";
  for (std::size_t i = 0; i < dims.size(); ++i) {
    if (i > 0) s += ", ";
    s += std::to_string(dims[i]);
  }
  return s + ")";
}

// Opens the group made of parts [0, count), creating missing groups when `create`.
H5::Group open_group(const H5::H5File& file, const std::vector<std::string>& parts,
                     std::size_t count, bool create) {
  H5::Group group = file.openGroup("/");
  for (std::size_t i = 0; i < count; ++i) {
    const std::string& name = parts[i];
    if (group.nameExists(name)) {
      if (group.childObjType(name) != H5O_TYPE_GROUP) {
        throw IoFailure(prefix_path(parts, i + 1) + " exists and is not a group");
      }
      group = group.openGroup(name);
    } else if (create) {
      group = group.createGroup(name);
    } else {
      throw IoFailure("no group " + prefix_path(parts, i + 1));
    }
  }
  return group;
}

H5::DataSet open_dataset(const H5::H5File& file, const std::vector<std::string>& parts) {
  if (parts.empty()) throw IoFailure("the root is a group, not a dataset");
  H5::Group parent = open_group(file, parts, parts.size() - 1, false);
  const std::string& leaf = parts.back();
  if (!parent.nameExists(leaf)) throw IoFailure("no such dataset");
  if (parent.childObjType(leaf) != H5O_TYPE_DATASET) throw IoFailure("not a dataset");
  return parent.openDataSet(leaf);
}

// Calls fn(H5::H5Object&) with the group or dataset at `parts`.
template <typename F>
void with_object(const H5::H5File& file, const std::vector<std::string>& parts, F&& fn) {
  if (parts.empty()) {
    H5::Group root = file.openGroup("/");
    fn(static_cast<H5::H5Object&>(root));
    return;
  }
  H5::Group parent = open_group(file, parts, parts.size() - 1, false);
  const std::string& leaf = parts.back();
  if (!parent.nameExists(leaf)) throw IoFailure("no such group or dataset");
  switch (parent.childObjType(leaf)) {
    case H5O_TYPE_GROUP: {
      H5::Group group = parent.openGroup(leaf);
      fn(static_cast<H5::H5Object&>(group));
      break;
    }
    case H5O_TYPE_DATASET: {
      H5::DataSet dataset = parent.openDataSet(leaf);
      fn(static_cast<H5::H5Object&>(dataset));
      break;
    }
    default:
      throw IoFailure("not a group or dataset");
  }
}

}  // namespace

Hdf5File::Hdf5File(std::filesystem::path path, std::unique_ptr<H5::H5File> file)
    : path_(std::move(path)), file_(std::move(file)) {}

Hdf5File::Hdf5File(Hdf5File&& other) noexcept = default;

Hdf5File& Hdf5File::operator=(Hdf5File&& other) noexcept {
  if (this != &other) {
    (void)close();
    path_ = std::move(other.path_);
    file_ = std::move(other.file_);
  }
  return *this;
}

void skip_hdf5_cleanup_at_exit() { H5dont_atexit(); }

Hdf5File::~Hdf5File() { (void)close(); }

Result<Hdf5File> Hdf5File::create(const std::filesystem::path& path) {
  return guard(path, "", "cannot create HDF5 file", [&]() -> Result<Hdf5File> {
    // The default (earliest) format keeps superblock version 0, which has no "file is open
    // for writing" flag, so a file left by a crashed process opens without h5clear.
    auto file = std::make_unique<H5::H5File>(path.string(), H5F_ACC_TRUNC);
    return Hdf5File(path, std::move(file));
  });
}

Result<Hdf5File> Hdf5File::open(const std::filesystem::path& path, Access access) {
  return guard(path, "", "cannot open HDF5 file", [&]() -> Result<Hdf5File> {
    const unsigned flags = access == Access::kReadWrite ? H5F_ACC_RDWR : H5F_ACC_RDONLY;
    auto file = std::make_unique<H5::H5File>(path.string(), flags);
    return Hdf5File(path, std::move(file));
  });
}

Status Hdf5File::flush() {
  return guard(path_, "", "cannot flush", [&]() -> Status {
    if (!file_) throw IoFailure("file is closed");
    file_->flush(H5F_SCOPE_LOCAL);
    return {};
  });
}

Status Hdf5File::close() {
  if (!file_) return {};
  auto file = std::move(file_);
  Status closed = guard(path_, "", "cannot close", [&]() -> Status {
    file->close();
    return {};
  });
  // A close that failed (its last writes found the disk full) leaves HDF5 a half-closed file:
  // the wrapper's destructor would close it again and crash the process, so it is let go.
  if (!closed.ok()) (void)file.release();
  return closed;
}

bool Hdf5File::exists(std::string_view path) const {
  if (!file_) return false;
  const Status found = guard(path_, path, "", [&]() -> Status {
    const auto parts = split_path(path);
    check_names(parts);
    H5::Group group = file_->openGroup("/");
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (!group.nameExists(parts[i])) throw IoFailure("missing");
      if (i + 1 < parts.size()) {
        if (group.childObjType(parts[i]) != H5O_TYPE_GROUP) throw IoFailure("not a group");
        group = group.openGroup(parts[i]);
      }
    }
    return {};
  });
  return found.ok();
}

Result<std::vector<std::string>> Hdf5File::children(std::string_view path) const {
  const std::string where = display_path(path);
  return guard(path_, where, "cannot list group", [&]() -> Result<std::vector<std::string>> {
    if (!file_) throw IoFailure("file is closed");
    const auto parts = split_path(path);
    check_names(parts);
    H5::Group group = open_group(*file_, parts, parts.size(), false);
    std::vector<std::string> names;
    const hsize_t n = group.getNumObjs();
    names.reserve(n);
    for (hsize_t i = 0; i < n; ++i) names.push_back(group.getObjnameByIdx(i));
    return names;
  });
}

Status Hdf5File::create_group(std::string_view path) {
  const std::string where = display_path(path);
  return guard(path_, where, "cannot create group", [&]() -> Status {
    if (!file_) throw IoFailure("file is closed");
    const auto parts = split_path(path);
    check_names(parts);
    open_group(*file_, parts, parts.size(), true);
    return {};
  });
}

template <DatasetElement T>
Status Hdf5File::write_any(std::string_view path, std::span<const T> data) {
  const std::string where = display_path(path);
  return guard(path_, where, "cannot write dataset", [&]() -> Status {
    if (!file_) throw IoFailure("file is closed");
    const auto parts = split_path(path);
    check_names(parts);
    if (parts.empty()) throw IoFailure("a dataset needs a name");
    std::vector<hsize_t> dims{data.size()};
    if constexpr (std::is_same_v<T, Vec3>) dims.push_back(3);

    H5::Group parent = open_group(*file_, parts, parts.size() - 1, true);
    const std::string& leaf = parts.back();
    H5::DataSet dataset;
    bool reuse = false;
    if (parent.nameExists(leaf)) {
      if (parent.childObjType(leaf) != H5O_TYPE_DATASET) {
        throw IoFailure("exists and is not a dataset");
      }
      H5::DataSet old = parent.openDataSet(leaf);
      if (describe(old.getDataType()) == type_name<T>() && extent(old.getSpace()) == dims) {
        dataset = old;
        reuse = true;
      } else {
        old.close();
        parent.unlink(leaf);
      }
    }
    if (!reuse) {
      const H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
      dataset = parent.createDataSet(leaf, stored_type<T>(), space);
    }
    if (!data.empty()) dataset.write(data.data(), memory_type<T>());
    return {};
  });
}

Status Hdf5File::write(std::string_view path, std::span<const double> data) {
  return write_any(path, data);
}
Status Hdf5File::write(std::string_view path, std::span<const std::int32_t> data) {
  return write_any(path, data);
}
Status Hdf5File::write(std::string_view path, std::span<const std::int64_t> data) {
  return write_any(path, data);
}
Status Hdf5File::write(std::string_view path, std::span<const std::uint64_t> data) {
  return write_any(path, data);
}
Status Hdf5File::write(std::string_view path, std::span<const std::uint8_t> data) {
  return write_any(path, data);
}
Status Hdf5File::write(std::string_view path, std::span<const Vec3> data) {
  return write_any(path, data);
}

template <DatasetElement T>
Result<std::vector<T>> Hdf5File::read(std::string_view path) const {
  const std::string where = display_path(path);
  return guard(path_, where, "cannot read dataset", [&]() -> Result<std::vector<T>> {
    if (!file_) throw IoFailure("file is closed");
    const auto parts = split_path(path);
    check_names(parts);
    H5::DataSet dataset = open_dataset(*file_, parts);
    const std::string stored = describe(dataset.getDataType());
    if (stored != type_name<T>()) {
      throw IoFailure("stored as " + stored + ", read as " + type_name<T>());
    }
    const H5::DataSpace space = dataset.getSpace();
    const auto dims = extent(space);
    const auto points = static_cast<std::size_t>(space.getSimpleExtentNpoints());
    std::vector<T> values;
    if constexpr (std::is_same_v<T, Vec3>) {
      if (dims.size() != 2 || dims[1] != 3) {
        throw IoFailure("shape " + shape_text(dims) + " is not n×3");
      }
      values.resize(dims[0]);
    } else {
      values.resize(points);
    }
    if (!values.empty()) dataset.read(values.data(), memory_type<T>());
    return values;
  });
}

template Result<std::vector<double>> Hdf5File::read(std::string_view) const;
template Result<std::vector<std::int32_t>> Hdf5File::read(std::string_view) const;
template Result<std::vector<std::int64_t>> Hdf5File::read(std::string_view) const;
template Result<std::vector<std::uint64_t>> Hdf5File::read(std::string_view) const;
template Result<std::vector<std::uint8_t>> Hdf5File::read(std::string_view) const;
template Result<std::vector<Vec3>> Hdf5File::read(std::string_view) const;

Result<std::vector<std::uint64_t>> Hdf5File::dimensions(std::string_view path) const {
  const std::string where = display_path(path);
  return guard(path_, where, "cannot read dimensions", [&]() -> Result<std::vector<std::uint64_t>> {
    if (!file_) throw IoFailure("file is closed");
    const auto parts = split_path(path);
    check_names(parts);
    const auto dims = extent(open_dataset(*file_, parts).getSpace());
    return std::vector<std::uint64_t>(dims.begin(), dims.end());
  });
}

Result<std::string> Hdf5File::element_type(std::string_view path) const {
  const std::string where = display_path(path);
  return guard(path_, where, "cannot read type", [&]() -> Result<std::string> {
    if (!file_) throw IoFailure("file is closed");
    const auto parts = split_path(path);
    check_names(parts);
    return describe(open_dataset(*file_, parts).getDataType());
  });
}

Status Hdf5File::remove(std::string_view path) {
  const std::string where = display_path(path);
  return guard(path_, where, "cannot remove", [&]() -> Status {
    if (!file_) throw IoFailure("file is closed");
    const auto parts = split_path(path);
    check_names(parts);
    if (parts.empty()) throw IoFailure("the root cannot be removed");
    H5::Group parent = open_group(*file_, parts, parts.size() - 1, false);
    if (!parent.nameExists(parts.back())) throw IoFailure("no such group or dataset");
    parent.unlink(parts.back());
    return {};
  });
}

Status Hdf5File::truncate(std::string_view path, std::uint64_t rows) {
  const std::string where = display_path(path);
  return guard(path_, where, "cannot truncate", [&]() -> Status {
    if (!file_) throw IoFailure("file is closed");
    const auto parts = split_path(path);
    check_names(parts);
    H5::DataSet dataset = open_dataset(*file_, parts);
    const H5::DataSpace space = dataset.getSpace();
    auto dims = extent(space);
    if (dims.empty() || max_extent(space)[0] != H5S_UNLIMITED) {
      throw IoFailure("dataset is not extendable");
    }
    if (rows > dims[0]) {
      throw IoFailure("has " + std::to_string(dims[0]) + " rows, cannot keep " +
                      std::to_string(rows));
    }
    dims[0] = rows;
    dataset.extend(dims.data());
    return {};
  });
}

template <ScalarElement T>
Status Hdf5File::append_values(std::string_view path, const T* values, std::size_t width,
                               int rank) {
  const std::string where = display_path(path);
  return guard(path_, where, "cannot append", [&]() -> Status {
    if (!file_) throw IoFailure("file is closed");
    const auto parts = split_path(path);
    check_names(parts);
    if (parts.empty()) throw IoFailure("a dataset needs a name");
    if (width == 0) throw IoFailure("a row needs at least one value");
    const hsize_t w = width;

    H5::Group parent = open_group(*file_, parts, parts.size() - 1, true);
    const std::string& leaf = parts.back();
    H5::DataSet dataset;
    std::vector<hsize_t> dims;
    if (!parent.nameExists(leaf)) {
      std::vector<hsize_t> initial{0};
      std::vector<hsize_t> maximum{H5S_UNLIMITED};
      std::vector<hsize_t> chunk{kChunk1d};
      if (rank == 2) {
        initial.push_back(w);
        maximum.push_back(w);
        chunk = {std::clamp<hsize_t>(kChunkTargetValues / w, 1, kMaxChunkRows), w};
      }
      const H5::DataSpace space(rank, initial.data(), maximum.data());
      H5::DSetCreatPropList properties;
      properties.setChunk(rank, chunk.data());
      dataset = parent.createDataSet(leaf, stored_type<T>(), space, properties);
      dims = initial;
    } else {
      if (parent.childObjType(leaf) != H5O_TYPE_DATASET) {
        throw IoFailure("exists and is not a dataset");
      }
      dataset = parent.openDataSet(leaf);
      const std::string stored = describe(dataset.getDataType());
      if (stored != type_name<T>()) {
        throw IoFailure("stored as " + stored + ", appending " + type_name<T>());
      }
      const H5::DataSpace space = dataset.getSpace();
      dims = extent(space);
      const auto maxdims = max_extent(space);
      if (static_cast<int>(dims.size()) != rank) {
        throw IoFailure("dataset has rank " + std::to_string(dims.size()) + ", appending rank " +
                        std::to_string(rank) + " data");
      }
      if (maxdims[0] != H5S_UNLIMITED) throw IoFailure("dataset is not extendable");
      if (rank == 2 && dims[1] != w) {
        throw IoFailure("rows have " + std::to_string(dims[1]) + " values, got " +
                        std::to_string(w));
      }
    }

    std::vector<hsize_t> grown = dims;
    grown[0] += 1;
    dataset.extend(grown.data());
    H5::DataSpace file_space = dataset.getSpace();
    std::vector<hsize_t> start(dims.size(), 0);
    start[0] = dims[0];
    std::vector<hsize_t> count = grown;
    count[0] = 1;
    file_space.selectHyperslab(H5S_SELECT_SET, count.data(), start.data());
    const H5::DataSpace memory_space(rank, count.data());
    dataset.write(values, memory_type<T>(), memory_space, file_space);
    return {};
  });
}

template <ScalarElement T>
Status Hdf5File::append(std::string_view path, T value) {
  return append_values(path, &value, 1, 1);
}

template <ScalarElement T>
Status Hdf5File::append_row(std::string_view path, std::span<const T> row) {
  return append_values(path, row.data(), row.size(), 2);
}

template Status Hdf5File::append(std::string_view, double);
template Status Hdf5File::append(std::string_view, std::int32_t);
template Status Hdf5File::append(std::string_view, std::int64_t);
template Status Hdf5File::append(std::string_view, std::uint64_t);
template Status Hdf5File::append(std::string_view, std::uint8_t);
template Status Hdf5File::append_row(std::string_view, std::span<const double>);
template Status Hdf5File::append_row(std::string_view, std::span<const std::int32_t>);
template Status Hdf5File::append_row(std::string_view, std::span<const std::int64_t>);
template Status Hdf5File::append_row(std::string_view, std::span<const std::uint64_t>);
template Status Hdf5File::append_row(std::string_view, std::span<const std::uint8_t>);

template <typename T>
Status Hdf5File::set_attribute_any(std::string_view object, std::string_view name, const T& value) {
  const std::string where = display_path(object);
  const std::string key(name);
  return guard(path_, where, "cannot set attribute '" + key + "'", [&]() -> Status {
    if (!file_) throw IoFailure("file is closed");
    if (key.empty()) throw IoFailure("an attribute needs a name");
    const auto parts = split_path(object);
    check_names(parts);
    with_object(*file_, parts, [&](H5::H5Object& target) {
      if (target.attrExists(key)) target.removeAttr(key);
      const H5::DataSpace scalar(H5S_SCALAR);
      if constexpr (std::is_same_v<T, std::string_view>) {
        // Variable-length, so long values (the case JSON) avoid the 64 KiB header limit.
        H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
        type.setCset(H5T_CSET_UTF8);
        H5::Attribute attribute = target.createAttribute(key, type, scalar);
        attribute.write(type, std::string(value));
      } else {
        H5::Attribute attribute = target.createAttribute(key, stored_type<T>(), scalar);
        attribute.write(memory_type<T>(), &value);
      }
    });
    return {};
  });
}

Status Hdf5File::set_attribute(std::string_view object, std::string_view name,
                               std::string_view value) {
  return set_attribute_any(object, name, value);
}
Status Hdf5File::set_attribute(std::string_view object, std::string_view name, double value) {
  return set_attribute_any(object, name, value);
}
Status Hdf5File::set_attribute(std::string_view object, std::string_view name, std::int64_t value) {
  return set_attribute_any(object, name, value);
}
Status Hdf5File::set_attribute(std::string_view object, std::string_view name,
                               std::uint64_t value) {
  return set_attribute_any(object, name, value);
}

bool Hdf5File::has_attribute(std::string_view object, std::string_view name) const {
  if (!file_) return false;
  bool found = false;
  const std::string key(name);
  (void)guard(path_, object, "", [&]() -> Status {
    const auto parts = split_path(object);
    check_names(parts);
    with_object(*file_, parts, [&](H5::H5Object& target) { found = target.attrExists(key); });
    return {};
  });
  return found;
}

template <AttributeValue T>
Result<T> Hdf5File::read_attribute(std::string_view object, std::string_view name) const {
  const std::string where = display_path(object);
  const std::string key(name);
  return guard(path_, where, "cannot read attribute '" + key + "'", [&]() -> Result<T> {
    if (!file_) throw IoFailure("file is closed");
    const auto parts = split_path(object);
    check_names(parts);
    T value{};
    with_object(*file_, parts, [&](H5::H5Object& target) {
      if (!target.attrExists(key)) throw IoFailure("no such attribute");
      H5::Attribute attribute = target.openAttribute(key);
      if (attribute.getSpace().getSimpleExtentNpoints() != 1) {
        throw IoFailure("attribute is not a single value");
      }
      const H5::DataType type = attribute.getDataType();
      const std::string stored = describe(type);
      const H5T_class_t type_class = type.getClass();
      if constexpr (std::is_same_v<T, std::string>) {
        if (type_class != H5T_STRING) throw IoFailure("stored as " + stored + ", not string");
        attribute.read(attribute.getStrType(), value);
      } else if constexpr (std::is_same_v<T, double>) {
        if (type_class != H5T_FLOAT) throw IoFailure("stored as " + stored + ", not a float");
        attribute.read(H5::PredType::NATIVE_DOUBLE, &value);
      } else {
        const bool want_signed = std::is_same_v<T, std::int64_t>;
        const bool is_signed =
            type_class == H5T_INTEGER && H5Tget_sign(type.getId()) != H5T_SGN_NONE;
        if (type_class != H5T_INTEGER || is_signed != want_signed) {
          throw IoFailure("stored as " + stored + ", read as " + type_name<T>());
        }
        attribute.read(memory_type<T>(), &value);
      }
    });
    return value;
  });
}

template Result<std::string> Hdf5File::read_attribute(std::string_view, std::string_view) const;
template Result<double> Hdf5File::read_attribute(std::string_view, std::string_view) const;
template Result<std::int64_t> Hdf5File::read_attribute(std::string_view, std::string_view) const;
template Result<std::uint64_t> Hdf5File::read_attribute(std::string_view, std::string_view) const;

}  // namespace hotbed::io
