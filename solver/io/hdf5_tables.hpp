// Tables of named columns in one HDF5 file, for the frames and contacts of large runs
// (output.tables: hdf5): the CSVs' columns, doubles in full precision. Each table is a
// group holding one extendable 1-D dataset per column (chunked, byte shuffle and deflate
// level 1) and its column order as the attribute `columns`; a column
// of labels (contacts' kind) is stored as small integer codes with the labels, comma
// separated, in its attribute `labels`. No object records a time, so a run's file is the
// same bytes every time.
//
// Like every output it is written under a temporary name (`.partial`) and renamed into
// place by commit(). Rows are appended a frame at a time; rows() gives a table's length,
// which a finished run's final checkpoint keeps, and restore() takes a file back to such
// lengths (a resumed run goes on from there).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace edem {

class Hdf5Tables {
 public:
  struct Column {
    enum class Type { Real, Integer, Label };
    std::string name;
    Type type = Type::Real;
    std::vector<std::string> labels;  // Label: code k is labels[k]
  };

  explicit Hdf5Tables(std::filesystem::path final_path);
  Hdf5Tables(const Hdf5Tables&) = delete;
  Hdf5Tables& operator=(const Hdf5Tables&) = delete;
  ~Hdf5Tables();

  // A table and its columns, created empty if the file has no such table, in chunks of
  // about `rows_per_append` rows (from 64 to 65,536): a frame's rows fill whole chunks, and
  // an append does not recompress a mostly empty one.
  void define(const std::string& table, std::vector<Column> columns,
              std::size_t rows_per_append = 65536);
  // n rows: for column c, values[c] points at n doubles (Real) or n int64s (Integer,
  // Label).
  void append(const std::string& table, std::size_t n, const std::vector<const void*>& values);
  std::uint64_t rows(const std::string& table) const;
  std::map<std::string, std::uint64_t> lengths() const;

  // The file as written so far (flushed), for a checkpoint to copy.
  const std::filesystem::path& flushed();
  // The tables from `from` (a checkpoint's copy, or the finished run's file), cut to
  // `lengths` (a table not named keeps all its rows).
  void restore(const std::filesystem::path& from,
               const std::map<std::string, std::uint64_t>& lengths = {});
  void commit();

 private:
  struct Table {
    std::vector<Column> columns;
    std::vector<std::int64_t> datasets;  // hid_t, one per column
    std::int64_t group = -1;
    std::uint64_t rows = 0;
    std::size_t rows_per_append = 65536;
  };
  void open(bool create);
  void close();
  void open_table(const std::string& name, Table& t);
  std::filesystem::path final_, temp_;
  std::int64_t file_ = -1;  // hid_t
  std::map<std::string, Table> tables_;
  bool committed_ = false;
};

}  // namespace edem
