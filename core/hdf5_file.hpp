#pragma once
// HDF5 data files (docs/design.md §5, docs/file_formats.md) over the HDF5 C++ API: groups addressed by
// path, double and integer datasets of any rank in C order (e.g. [z][y][x][comp]), each carrying
// a `units` attribute, string and numeric attributes on the file, groups and datasets, and
// extendable time series (chunked, unlimited first dimension). Every file gets a root attribute
// `/format_version`.
//
// Errors: reading a file that is missing, not HDF5 or corrupt, or a dataset/attribute that is
// absent, throws mlf::InputError naming the file and the object (exit status 2). A failed write
// throws std::runtime_error naming the file and the object. HDF5's own error-stack printing is
// switched off; its detail message is appended to ours instead.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace H5 {
class H5File;
class DataSet;
class H5Object;
}  // namespace H5

namespace mlf {

// Version of the layout conventions of our files; bump it when a reader would need to change.
inline constexpr std::int64_t kHdf5FormatVersion = 1;

using Shape = std::vector<std::size_t>;

template <class T>
struct Hdf5Dataset {
    std::vector<T> values;  // C order
    Shape shape;
    std::string units;
};

class Hdf5Series;

class Hdf5File {
  public:
    // Creates (truncating) a file and writes `/format_version` and `/producer`.
    // Files are opened without HDF5's file lock (1.10.7+), so ParaView or h5py can look at a series
    // while the run still writes it: they see the steps flushed so far (a read that coincides with
    // a write may fail and can simply be repeated). Whole files appear atomically by rename.
    static Hdf5File create(const std::filesystem::path& file);
    // Opens an existing file; throws InputError if it is missing or not a readable HDF5 file.
    static Hdf5File open_read(const std::filesystem::path& file);
    static Hdf5File open_read_write(const std::filesystem::path& file);

    Hdf5File(Hdf5File&&) noexcept;
    Hdf5File& operator=(Hdf5File&&) noexcept;
    ~Hdf5File();

    const std::filesystem::path& path() const { return path_; }
    void flush();
    void close();

    // Creates the group and any missing parents; an existing group is left as it is.
    void create_group(const std::string& group);
    // True if `object` (a group or dataset path; every parent may be missing) exists.
    bool exists(const std::string& object) const;
    bool is_dataset(const std::string& object) const;
    // Names of the members of `group`, sorted.
    std::vector<std::string> list(const std::string& group = "/") const;
    // Unlinks a group (with everything in it) or a dataset; HDF5 does not shrink the file.
    void remove(const std::string& object);

    // Datasets: `values.size()` must equal the product of `shape`; missing parent groups are
    // created; `units` is required (use "1" for dimensionless quantities).
    void write(const std::string& dataset, std::span<const double> values, const Shape& shape,
               const std::string& units);
    void write(const std::string& dataset, std::span<const std::int64_t> values, const Shape& shape,
               const std::string& units);
    void write(const std::string& dataset, std::span<const std::int32_t> values, const Shape& shape,
               const std::string& units);

    Hdf5Dataset<double> read_reals(const std::string& dataset) const;
    Hdf5Dataset<std::int64_t> read_integers(const std::string& dataset) const;
    Shape shape(const std::string& dataset) const;
    std::string units(const std::string& dataset) const;

    // Attributes on `object` ("/" is the file itself); an existing attribute is replaced.
    void set_attribute(const std::string& object, const std::string& name, const std::string& value);
    void set_attribute(const std::string& object, const std::string& name, const char* value);
    void set_attribute(const std::string& object, const std::string& name, double value);
    void set_attribute(const std::string& object, const std::string& name, std::int64_t value);
    void set_attribute(const std::string& object, const std::string& name, std::span<const double> values);
    bool has_attribute(const std::string& object, const std::string& name) const;
    std::string string_attribute(const std::string& object, const std::string& name) const;
    double real_attribute(const std::string& object, const std::string& name) const;
    std::int64_t integer_attribute(const std::string& object, const std::string& name) const;
    std::vector<double> reals_attribute(const std::string& object, const std::string& name) const;

    // Time series: an extendable dataset of rows of shape `row_shape` (empty for a scalar series),
    // starting with zero rows. `chunk_rows` rows are stored per chunk.
    Hdf5Series create_series(const std::string& dataset, const Shape& row_shape, const std::string& units,
                             std::size_t chunk_rows = 64);
    Hdf5Series open_series(const std::string& dataset);

  private:
    friend class Hdf5Series;
    Hdf5File(std::filesystem::path file, std::unique_ptr<H5::H5File> handle);
    H5::H5File& handle() const;
    void write_any(const std::string& dataset, const void* data, std::size_t count, const Shape& shape,
                   const std::string& units, bool integer, int bytes);
    std::string where(const std::string& object) const;
    // Runs `fn` on the group or dataset at `object`; InputError if it does not exist.
    void with_object(const std::string& object, const std::function<void(H5::H5Object&)>& fn) const;
    H5::DataSet open_dataset(const std::string& dataset) const;

    std::filesystem::path path_;
    std::unique_ptr<H5::H5File> file_;
};

// One extendable dataset; append() adds a row and flushes the file so a crashed run keeps every
// completed row.
class Hdf5Series {
  public:
    Hdf5Series(Hdf5Series&&) noexcept;
    Hdf5Series& operator=(Hdf5Series&&) noexcept;
    ~Hdf5Series();

    void append(double value);                  // scalar series
    void append(std::span<const double> row);   // row of the declared shape
    std::size_t size() const { return rows_; }  // rows written so far
    const Shape& row_shape() const { return row_shape_; }

  private:
    friend class Hdf5File;
    Hdf5Series(std::filesystem::path file, std::string name, std::unique_ptr<H5::DataSet> dataset,
               Shape row_shape, std::size_t rows);

    std::filesystem::path file_;  // for messages; the dataset handle keeps the file open
    std::string name_;
    std::unique_ptr<H5::DataSet> dataset_;
    Shape row_shape_;
    std::size_t row_size_ = 1;
    std::size_t rows_ = 0;
};

// True once HDF5 failed to close a file (a full disk): HDF5's clean-up at program exit would then
// crash on that file, so the program ends with std::_Exit instead (workflows/main.cpp).
bool hdf5_needs_quick_exit();

// Writes a whole HDF5 file atomically: `fill` receives a file created at a temporary name, which
// is closed and renamed to `target` only if `fill` returns normally (core/atomic_file.hpp).
void write_hdf5_atomic(const std::filesystem::path& target, const std::function<void(Hdf5File&)>& fill);

}  // namespace mlf
