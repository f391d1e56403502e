#include "io/hdf5_tables.hpp"

#include <hdf5.h>

#include <algorithm>
#include <stdexcept>
#include <system_error>
#include <type_traits>

namespace edem {

namespace fs = std::filesystem;

namespace {

static_assert(std::is_same_v<hid_t, std::int64_t>, "HDF5 1.10 or later");

// HDF5 calls return a negative value on failure: one error naming the file, and HDF5's
// own error stack kept off the terminal (H5Eset_auto in the constructor).
hid_t check(hid_t id, const fs::path& file, const char* what) {
  if (id < 0)
    throw std::runtime_error(std::string("HDF5: cannot ") + what + " in " + file.string());
  return id;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : ",") + p;
  return out;
}

void string_attribute(hid_t object, const char* name, const std::string& value,
                      const fs::path& file) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = check(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), file,
                        "write an attribute");
  const herr_t ok = H5Awrite(a, type, value.empty() ? "" : value.c_str());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  check(ok, file, "write an attribute");
}

}  // namespace

Hdf5Tables::Hdf5Tables(fs::path final_path) : final_(std::move(final_path)) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  temp_ = final_;
  temp_ += ".partial";
  open(true);
}

Hdf5Tables::~Hdf5Tables() {
  close();
  if (committed_) return;
  std::error_code ec;
  fs::remove(temp_, ec);
}

void Hdf5Tables::open(bool create) {
  file_ = create ? H5Fcreate(temp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)
                 : H5Fopen(temp_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  check(file_, temp_, create ? "create the file" : "open the file");
}

void Hdf5Tables::close() {
  for (auto& [name, t] : tables_) {
    for (hid_t d : t.datasets) H5Dclose(d);
    t.datasets.clear();
    if (t.group >= 0) H5Gclose(t.group);
    t.group = -1;
  }
  if (file_ >= 0) H5Fclose(file_);
  file_ = -1;
}

void Hdf5Tables::define(const std::string& table, std::vector<Column> columns,
                        std::size_t rows_per_append) {
  Table& t = tables_[table];
  t.columns = std::move(columns);
  t.rows_per_append = rows_per_append;
  if (H5Lexists(file_, table.c_str(), H5P_DEFAULT) > 0) {
    open_table(table, t);
    return;
  }
  // No modification times on the objects: the same run, the same bytes.
  const hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(gcpl, false);
  t.group = check(H5Gcreate2(file_, table.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), temp_,
                  "create a table");
  H5Pclose(gcpl);
  std::vector<std::string> names;
  for (const auto& c : t.columns) names.push_back(c.name);
  string_attribute(t.group, "columns", joined(names), temp_);
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
  const hid_t space = H5Screate_simple(1, &zero, &unlimited);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  const hsize_t chunk = std::clamp<std::size_t>(rows_per_append, 64, 65536);
  H5Pset_chunk(dcpl, 1, &chunk);
  H5Pset_shuffle(dcpl);
  H5Pset_deflate(dcpl, 1);
  H5Pset_obj_track_times(dcpl, false);
  for (const auto& c : t.columns) {
    const hid_t type = c.type == Column::Type::Real      ? H5T_IEEE_F64LE
                       : c.type == Column::Type::Integer ? H5T_STD_I64LE
                                                         : H5T_STD_I8LE;
    const hid_t d =
        check(H5Dcreate2(t.group, c.name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
              temp_, "create a column");
    if (c.type == Column::Type::Label) string_attribute(d, "labels", joined(c.labels), temp_);
    t.datasets.push_back(d);
  }
  H5Pclose(dcpl);
  H5Sclose(space);
  t.rows = 0;
}

void Hdf5Tables::open_table(const std::string& name, Table& t) {
  t.group = check(H5Gopen2(file_, name.c_str(), H5P_DEFAULT), temp_, "open a table");
  t.datasets.clear();
  for (const auto& c : t.columns) {
    const hid_t d = check(H5Dopen2(t.group, c.name.c_str(), H5P_DEFAULT), temp_, "open a column");
    const hid_t space = H5Dget_space(d);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    H5Sclose(space);
    t.datasets.push_back(d);
    t.rows = n;
  }
}

void Hdf5Tables::append(const std::string& table, std::size_t n,
                        const std::vector<const void*>& values) {
  Table& t = tables_.at(table);
  if (values.size() != t.columns.size()) throw std::logic_error("HDF5 table: wrong columns");
  if (n == 0) return;
  const hsize_t count = n, start = t.rows, total = t.rows + n;
  const hid_t memory = H5Screate_simple(1, &count, nullptr);
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const hid_t d = t.datasets[c];
    check(H5Dset_extent(d, &total), temp_, "extend a column");
    const hid_t space = H5Dget_space(d);
    H5Sselect_hyperslab(space, H5S_SELECT_SET, &start, nullptr, &count, nullptr);
    const hid_t type =
        t.columns[c].type == Column::Type::Real ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
    const herr_t ok = H5Dwrite(d, type, memory, space, H5P_DEFAULT, values[c]);
    H5Sclose(space);
    check(ok, temp_, "write a column");
  }
  H5Sclose(memory);
  t.rows = total;
}

std::uint64_t Hdf5Tables::rows(const std::string& table) const { return tables_.at(table).rows; }

std::map<std::string, std::uint64_t> Hdf5Tables::lengths() const {
  std::map<std::string, std::uint64_t> out;
  for (const auto& [name, t] : tables_) out[name] = t.rows;
  return out;
}

const fs::path& Hdf5Tables::flushed() {
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), temp_, "flush the file");
  return temp_;
}

void Hdf5Tables::restore(const fs::path& from,
                         const std::map<std::string, std::uint64_t>& lengths) {
  close();
  fs::copy_file(from, temp_, fs::copy_options::overwrite_existing);
  open(false);
  // Each table again: opened, or made empty where the earlier stage had none (contacts
  // turned on by a later stage).
  auto defined = std::move(tables_);
  tables_.clear();
  for (auto& [name, t] : defined) define(name, std::move(t.columns), t.rows_per_append);
  for (const auto& [name, n] : lengths) {
    const auto it = tables_.find(name);
    if (it == tables_.end()) continue;
    Table& t = it->second;
    if (n > t.rows)
      throw std::runtime_error("the finished run's " + final_.filename().string() + " table " +
                               name + " is shorter than its checkpoint says");
    const hsize_t rows = n;
    for (hid_t d : t.datasets) check(H5Dset_extent(d, &rows), temp_, "cut a column");
    t.rows = n;
  }
}

void Hdf5Tables::commit() {
  close();
  fs::rename(temp_, final_);
  committed_ = true;
}

}  // namespace edem
