#include "core/hdf5_file.hpp"

#include <H5Cpp.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <numeric>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/manifest.hpp"
#include "core/strings.hpp"

namespace mlf {

namespace {

// The reason the operating system gave for the last failed HDF5 call that came from a failed
// system call ("No space left on device"): HDF5's file drivers put "errno = N" into a description
// on its error stack. The stack is read when the error happens (HDF5 calls the "auto" function
// then), because the handles closed while the exception unwinds clear it.
thread_local std::string last_system_reason;

herr_t record_system_reason(hid_t stack, void*) {
    H5Ewalk2(
        stack, H5E_WALK_DOWNWARD,
        [](unsigned, const H5E_error2_t* err, void*) -> herr_t {
            const char* at = err && err->desc ? std::strstr(err->desc, "errno = ") : nullptr;
            if (at) {
                const long code = std::strtol(at + 8, nullptr, 10);
                if (code > 0) last_system_reason = std::strerror(static_cast<int>(code));
            }
            return 0;
        },
        nullptr);
    return 0;
}

// HDF5 prints its error stack to stderr by default; our exceptions carry the message instead.
void silence_hdf5() {
    static const bool done = [] {
        H5::Exception::dontPrint();
        H5Eset_auto2(H5E_DEFAULT, record_system_reason, nullptr);
        return true;
    }();
    (void)done;
}

std::string absolute_name(const std::string& object) {
    if (object.empty() || object == "/") return "/";
    std::string out = object.front() == '/' ? object : "/" + object;
    while (out.size() > 1 && out.back() == '/') out.pop_back();
    return out;
}

std::string parent_name(const std::string& absolute) {
    const auto slash = absolute.find_last_of('/');
    return slash == 0 ? std::string("/") : absolute.substr(0, slash);
}

std::string detail(const H5::Exception& e) {
    const std::string d = e.getDetailMsg();
    std::string text = d.empty() ? std::string("HDF5 error") : d;
    if (!last_system_reason.empty()) text = last_system_reason + " (" + text + ")";
    last_system_reason.clear();
    return text;
}

std::size_t element_count(const Shape& shape) {
    return std::accumulate(shape.begin(), shape.end(), std::size_t{1}, std::multiplies<>());
}

std::vector<hsize_t> to_hsize(const Shape& shape) {
    return {shape.begin(), shape.end()};
}

H5::DataSpace make_space(const Shape& shape) {
    if (shape.empty()) return H5::DataSpace(H5S_SCALAR);
    const auto dims = to_hsize(shape);
    return H5::DataSpace(static_cast<int>(dims.size()), dims.data());
}

Shape shape_of(const H5::DataSpace& space) {
    const int rank = space.getSimpleExtentNdims();
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    if (rank > 0) space.getSimpleExtentDims(dims.data());
    return {dims.begin(), dims.end()};
}

H5::StrType variable_string() {
    return H5::StrType(H5::PredType::C_S1, H5T_VARIABLE);
}

H5::LinkCreatPropList with_parents() {
    H5::LinkCreatPropList lcpl;
    lcpl.setCreateIntermediateGroup(true);
    return lcpl;
}

// Runs `fn`, turning HDF5 exceptions into InputError (reads) with the file and object named.
template <class F>
auto guard_read(const std::string& where, F&& fn) {
    try {
        return fn();
    } catch (const H5::Exception& e) {
        throw InputError(fmt::format("{}: cannot read: {}", where, detail(e)));
    }
}

template <class F>
auto guard_write(const std::string& where, F&& fn) {
    try {
        return fn();
    } catch (const H5::Exception& e) {
        throw std::runtime_error(fmt::format("{}: cannot write: {}", where, detail(e)));
    }
}

// HDF5 1.10.7+ locks every file it opens (exclusive while writing), so a viewer cannot open a
// series until the run ends. We never lock: whole files appear atomically by rename and a growing
// series is flushed after each step, so the lock would protect nothing that matters; and within
// one process HDF5 only shares an open file between handles with the same locking setting, so
// every open here uses this one property list.
H5::FileAccPropList unlocked_access() {
    H5::FileAccPropList fapl;
    if (H5Pset_file_locking(fapl.getId(), false, true) < 0)
        throw std::runtime_error("cannot switch off HDF5 file locking");
    return fapl;
}

}  // namespace

namespace {
bool hdf5_state_damaged = false;
}  // namespace

bool hdf5_needs_quick_exit() { return hdf5_state_damaged; }

namespace {
// Closes a dataset after a failed write. As for a file (Hdf5File::close), a handle whose close
// fails is abandoned rather than closed again by ~DataSet (which prints to stderr), and the
// program ends without HDF5's clean-up.
void close_or_abandon(std::unique_ptr<H5::DataSet>& d) noexcept {
    if (!d) return;
    try {
        d->close();
    } catch (const H5::Exception&) {
        (void)d.release();
        hdf5_state_damaged = true;
    }
}
}  // namespace

// --- file -----------------------------------------------------------------------------------

Hdf5File::Hdf5File(std::filesystem::path file, std::unique_ptr<H5::H5File> handle)
    : path_(std::move(file)), file_(std::move(handle)) {}
Hdf5File::Hdf5File(Hdf5File&&) noexcept = default;
Hdf5File& Hdf5File::operator=(Hdf5File&&) noexcept = default;
Hdf5File::~Hdf5File() {
    try {
        close();
    } catch (...) {  // a destructor must not throw; close() explicitly to see errors
    }
}

Hdf5File Hdf5File::create(const std::filesystem::path& file) {
    silence_hdf5();
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    auto handle = guard_write(fmt::format("HDF5 file '{}'", file.string()), [&] {
        return std::make_unique<H5::H5File>(file.string(), H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT,
                                            unlocked_access());
    });
    Hdf5File out(file, std::move(handle));
    out.set_attribute("/", "format_version", kHdf5FormatVersion);
    out.set_attribute("/", "producer", "mlf " + program_version());
    return out;
}

Hdf5File Hdf5File::open_read(const std::filesystem::path& file) {
    silence_hdf5();
    if (!std::filesystem::is_regular_file(file))
        throw InputError(fmt::format("HDF5 file '{}' does not exist", file.string()));
    try {
        return Hdf5File(
            file, std::make_unique<H5::H5File>(file.string(), H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT,
                                               unlocked_access()));
    } catch (const H5::Exception& e) {
        bool signature = false;
        try {
            signature = H5::H5File::isHdf5(file.string());
        } catch (const H5::Exception&) {
        }
        if (!signature)
            throw InputError(
                fmt::format("'{}' is not an HDF5 file (no HDF5 signature; another format?)", file.string()));
        throw InputError(
            fmt::format("'{}' is a damaged HDF5 file (truncated or corrupt): {}", file.string(), detail(e)));
    }
}

Hdf5File Hdf5File::open_read_write(const std::filesystem::path& file) {
    silence_hdf5();
    if (!std::filesystem::is_regular_file(file))
        throw InputError(fmt::format("HDF5 file '{}' does not exist", file.string()));
    try {
        return Hdf5File(
            file, std::make_unique<H5::H5File>(file.string(), H5F_ACC_RDWR, H5::FileCreatPropList::DEFAULT,
                                               unlocked_access()));
    } catch (const H5::Exception& e) {
        throw InputError(
            fmt::format("cannot open '{}' for writing as an HDF5 file: {}", file.string(), detail(e)));
    }
}

H5::H5File& Hdf5File::handle() const {
    if (!file_) throw std::logic_error(fmt::format("HDF5 file '{}' is already closed", path_.string()));
    return *file_;
}

std::string Hdf5File::where(const std::string& object) const {
    return fmt::format("HDF5 file '{}', object '{}'", path_.string(), absolute_name(object));
}

void Hdf5File::flush() {
    guard_write(where("/"), [&] { handle().flush(H5F_SCOPE_GLOBAL); });
}

void Hdf5File::close() {
    if (!file_) return;
    auto handle = std::move(file_);
    try {
        handle->close();
    } catch (const H5::Exception& e) {
        // After a failed H5Fclose (e.g. the disk is full) HDF5 keeps the id, and closing it a
        // second time (which ~H5File would do, and HDF5's own clean-up at exit) crashes inside
        // HDF5: the handle is abandoned instead and the program must end without that clean-up.
        const std::string message = fmt::format("{}: cannot write: {}", where("/"), detail(e));
        (void)handle.release();
        hdf5_state_damaged = true;
        throw std::runtime_error(message);
    }
}

// --- groups ---------------------------------------------------------------------------------

bool Hdf5File::exists(const std::string& object) const {
    const std::string name = absolute_name(object);
    if (name == "/") return true;
    return guard_read(where(name), [&] {
        // H5Lexists fails (rather than returning false) when a parent is missing: walk down.
        std::string prefix;
        for (const auto& part : split(name.substr(1), '/')) {
            prefix += "/" + part;
            if (!handle().nameExists(prefix)) return false;
        }
        return true;
    });
}

bool Hdf5File::is_dataset(const std::string& object) const {
    const std::string name = absolute_name(object);
    if (name == "/" || !exists(name)) return false;
    return guard_read(where(name), [&] { return handle().childObjType(name) == H5O_TYPE_DATASET; });
}

void Hdf5File::create_group(const std::string& group) {
    const std::string name = absolute_name(group);
    if (exists(name)) {
        if (is_dataset(name)) throw std::runtime_error(where(name) + ": exists as a dataset, not a group");
        return;
    }
    guard_write(where(name), [&] { handle().createGroup(name, with_parents()); });
}

std::vector<std::string> Hdf5File::list(const std::string& group) const {
    const std::string name = absolute_name(group);
    if (!exists(name) || is_dataset(name)) throw InputError(where(name) + ": no such group");
    return guard_read(where(name), [&] {
        H5::Group g = handle().openGroup(name);
        std::vector<std::string> out;
        for (hsize_t i = 0; i < g.getNumObjs(); ++i) out.push_back(g.getObjnameByIdx(i));
        std::sort(out.begin(), out.end());
        return out;
    });
}

void Hdf5File::remove(const std::string& object) {
    const std::string name = absolute_name(object);
    if (name == "/" || !exists(name)) throw std::runtime_error(where(name) + ": nothing to remove");
    guard_write(where(name), [&] { handle().unlink(name); });
}

// --- datasets -------------------------------------------------------------------------------

void Hdf5File::write(const std::string& dataset, std::span<const double> values, const Shape& shape,
                     const std::string& units) {
    write_any(dataset, values.data(), values.size(), shape, units, false, 8);
}
void Hdf5File::write(const std::string& dataset, std::span<const std::int64_t> values, const Shape& shape,
                     const std::string& units) {
    write_any(dataset, values.data(), values.size(), shape, units, true, 8);
}
void Hdf5File::write(const std::string& dataset, std::span<const std::int32_t> values, const Shape& shape,
                     const std::string& units) {
    write_any(dataset, values.data(), values.size(), shape, units, true, 4);
}

void Hdf5File::write_any(const std::string& dataset, const void* data, std::size_t count, const Shape& shape,
                         const std::string& units, bool integer, int bytes) {
    const std::string name = absolute_name(dataset);
    if (units.empty())
        throw std::invalid_argument(where(name) + ": every dataset needs units (\"1\" if dimensionless)");
    if (element_count(shape) != count)
        throw std::invalid_argument(
            fmt::format("{}: {} values do not fill shape [{}]", where(name), count, fmt::join(shape, ", ")));
    if (exists(name)) throw std::runtime_error(where(name) + ": already exists");
    const H5::PredType& type = !integer     ? H5::PredType::NATIVE_DOUBLE
                               : bytes == 8 ? H5::PredType::NATIVE_INT64
                                            : H5::PredType::NATIVE_INT32;
    guard_write(where(name), [&] {
        auto d = std::make_unique<H5::DataSet>(handle().createDataSet(
            name, type, make_space(shape), H5::DSetCreatPropList::DEFAULT, H5::DSetAccPropList::DEFAULT, with_parents()));
        try {
            if (count > 0) d->write(data, type);
            d->close();
        } catch (const H5::Exception&) {
            close_or_abandon(d);
            throw;
        }
    });
    set_attribute(name, "units", units);
}

H5::DataSet Hdf5File::open_dataset(const std::string& dataset) const {
    const std::string name = absolute_name(dataset);
    if (!is_dataset(name)) {
        const std::string parent = parent_name(name);
        std::vector<std::string> siblings;
        if (exists(parent) && !is_dataset(parent)) siblings = list(parent);
        const std::string leaf = name.substr(name.find_last_of('/') + 1);
        throw InputError(fmt::format("HDF5 file '{}' has no dataset '{}'{}", path_.string(), name,
                                     did_you_mean(leaf, siblings)));
    }
    return guard_read(where(name), [&] { return handle().openDataSet(name); });
}

Shape Hdf5File::shape(const std::string& dataset) const {
    H5::DataSet d = open_dataset(dataset);
    return guard_read(where(dataset), [&] { return shape_of(d.getSpace()); });
}

std::string Hdf5File::units(const std::string& dataset) const {
    open_dataset(dataset);  // a clear message if it is missing
    return has_attribute(dataset, "units") ? string_attribute(dataset, "units") : std::string{};
}

Hdf5Dataset<double> Hdf5File::read_reals(const std::string& dataset) const {
    H5::DataSet d = open_dataset(dataset);
    Hdf5Dataset<double> out;
    guard_read(where(dataset), [&] {
        const H5T_class_t cls = d.getTypeClass();
        if (cls != H5T_FLOAT && cls != H5T_INTEGER) throw InputError(where(dataset) + ": is not numeric");
        out.shape = shape_of(d.getSpace());
        out.values.resize(element_count(out.shape));
        if (!out.values.empty()) d.read(out.values.data(), H5::PredType::NATIVE_DOUBLE);
    });
    out.units = units(dataset);
    return out;
}

Hdf5Dataset<std::int64_t> Hdf5File::read_integers(const std::string& dataset) const {
    H5::DataSet d = open_dataset(dataset);
    Hdf5Dataset<std::int64_t> out;
    guard_read(where(dataset), [&] {
        if (d.getTypeClass() != H5T_INTEGER)
            throw InputError(where(dataset) + ": holds non-integer values, integers expected");
        out.shape = shape_of(d.getSpace());
        out.values.resize(element_count(out.shape));
        if (!out.values.empty()) d.read(out.values.data(), H5::PredType::NATIVE_INT64);
    });
    out.units = units(dataset);
    return out;
}

// --- attributes -----------------------------------------------------------------------------

void Hdf5File::with_object(const std::string& object, const std::function<void(H5::H5Object&)>& fn) const {
    const std::string name = absolute_name(object);
    if (!exists(name))
        throw InputError(fmt::format("HDF5 file '{}' has no object '{}'", path_.string(), name));
    if (is_dataset(name)) {
        H5::DataSet d = handle().openDataSet(name);
        fn(d);
    } else {
        H5::Group g = handle().openGroup(name);
        fn(g);
    }
}

namespace {
void replace_attribute(H5::H5Object& obj, const std::string& name, const H5::DataType& type,
                       const H5::DataSpace& space, const void* data) {
    if (obj.attrExists(name)) obj.removeAttr(name);
    obj.createAttribute(name, type, space).write(type, data);
}
}  // namespace

void Hdf5File::set_attribute(const std::string& object, const std::string& name, const std::string& value) {
    guard_write(where(object) + " attribute '" + name + "'", [&] {
        with_object(object, [&](H5::H5Object& obj) {
            if (obj.attrExists(name)) obj.removeAttr(name);
            const auto type = variable_string();
            obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value);
        });
    });
}

void Hdf5File::set_attribute(const std::string& object, const std::string& name, const char* value) {
    set_attribute(object, name, std::string(value));
}

void Hdf5File::set_attribute(const std::string& object, const std::string& name, double value) {
    guard_write(where(object) + " attribute '" + name + "'", [&] {
        with_object(object, [&](H5::H5Object& obj) {
            replace_attribute(obj, name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR), &value);
        });
    });
}

void Hdf5File::set_attribute(const std::string& object, const std::string& name, std::int64_t value) {
    guard_write(where(object) + " attribute '" + name + "'", [&] {
        with_object(object, [&](H5::H5Object& obj) {
            replace_attribute(obj, name, H5::PredType::NATIVE_INT64, H5::DataSpace(H5S_SCALAR), &value);
        });
    });
}

void Hdf5File::set_attribute(const std::string& object, const std::string& name,
                             std::span<const double> values) {
    guard_write(where(object) + " attribute '" + name + "'", [&] {
        with_object(object, [&](H5::H5Object& obj) {
            replace_attribute(obj, name, H5::PredType::NATIVE_DOUBLE, make_space({values.size()}),
                              values.data());
        });
    });
}

bool Hdf5File::has_attribute(const std::string& object, const std::string& name) const {
    bool found = false;
    guard_read(where(object),
               [&] { with_object(object, [&](H5::H5Object& obj) { found = obj.attrExists(name); }); });
    return found;
}

namespace {
// Opens attribute `name` of `obj` or throws InputError naming it.
H5::Attribute open_attribute(H5::H5Object& obj, const std::string& where, const std::string& name) {
    if (!obj.attrExists(name)) throw InputError(fmt::format("{} has no attribute '{}'", where, name));
    return obj.openAttribute(name);
}
}  // namespace

std::string Hdf5File::string_attribute(const std::string& object, const std::string& name) const {
    std::string out;
    guard_read(where(object), [&] {
        with_object(object, [&](H5::H5Object& obj) {
            H5::Attribute a = open_attribute(obj, where(object), name);
            if (a.getTypeClass() != H5T_STRING)
                throw InputError(fmt::format("{} attribute '{}' is not a string", where(object), name));
            a.read(a.getStrType(), out);
        });
    });
    return out;
}

std::vector<double> Hdf5File::reals_attribute(const std::string& object, const std::string& name) const {
    std::vector<double> out;
    guard_read(where(object), [&] {
        with_object(object, [&](H5::H5Object& obj) {
            H5::Attribute a = open_attribute(obj, where(object), name);
            if (a.getTypeClass() != H5T_FLOAT && a.getTypeClass() != H5T_INTEGER)
                throw InputError(fmt::format("{} attribute '{}' is not numeric", where(object), name));
            out.resize(element_count(shape_of(a.getSpace())));
            if (!out.empty()) a.read(H5::PredType::NATIVE_DOUBLE, out.data());
        });
    });
    return out;
}

double Hdf5File::real_attribute(const std::string& object, const std::string& name) const {
    const auto values = reals_attribute(object, name);
    if (values.size() != 1)
        throw InputError(fmt::format("{} attribute '{}' holds {} values, one expected", where(object), name,
                                     values.size()));
    return values.front();
}

std::int64_t Hdf5File::integer_attribute(const std::string& object, const std::string& name) const {
    std::int64_t out = 0;
    guard_read(where(object), [&] {
        with_object(object, [&](H5::H5Object& obj) {
            H5::Attribute a = open_attribute(obj, where(object), name);
            if (a.getTypeClass() != H5T_INTEGER || element_count(shape_of(a.getSpace())) != 1)
                throw InputError(fmt::format("{} attribute '{}' is not one integer", where(object), name));
            a.read(H5::PredType::NATIVE_INT64, &out);
        });
    });
    return out;
}

// --- time series ----------------------------------------------------------------------------

Hdf5Series Hdf5File::create_series(const std::string& dataset, const Shape& row_shape,
                                   const std::string& units, std::size_t chunk_rows) {
    const std::string name = absolute_name(dataset);
    if (units.empty())
        throw std::invalid_argument(where(name) + ": every dataset needs units (\"1\" if dimensionless)");
    if (exists(name)) throw std::runtime_error(where(name) + ": already exists");
    std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED}, chunk{std::max<hsize_t>(chunk_rows, 1)};
    for (std::size_t n : row_shape) {
        dims.push_back(n);
        max_dims.push_back(n);
        chunk.push_back(std::max<hsize_t>(n, 1));
    }
    auto d = guard_write(where(name), [&] {
        H5::DSetCreatPropList dcpl;
        dcpl.setChunk(static_cast<int>(chunk.size()), chunk.data());
        H5::DataSpace space(static_cast<int>(dims.size()), dims.data(), max_dims.data());
        return std::make_unique<H5::DataSet>(handle().createDataSet(
            name, H5::PredType::NATIVE_DOUBLE, space, dcpl, H5::DSetAccPropList::DEFAULT, with_parents()));
    });
    set_attribute(name, "units", units);
    return Hdf5Series(path_, name, std::move(d), row_shape, 0);
}

Hdf5Series Hdf5File::open_series(const std::string& dataset) {
    auto d = std::make_unique<H5::DataSet>(open_dataset(dataset));
    return guard_read(where(dataset), [&] {
        H5::DataSpace space = d->getSpace();
        const int rank = space.getSimpleExtentNdims();
        std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0))), max_dims(dims.size());
        if (rank > 0) space.getSimpleExtentDims(dims.data(), max_dims.data());
        if (rank < 1 || max_dims[0] != H5S_UNLIMITED)
            throw InputError(where(dataset) + ": is not an extendable time series");
        const Shape row(dims.begin() + 1, dims.end());
        return Hdf5Series(path_, absolute_name(dataset), std::move(d), row, dims[0]);
    });
}

Hdf5Series::Hdf5Series(std::filesystem::path file, std::string name, std::unique_ptr<H5::DataSet> dataset,
                       Shape row_shape, std::size_t rows)
    : file_(std::move(file)),
      name_(std::move(name)),
      dataset_(std::move(dataset)),
      row_shape_(std::move(row_shape)),
      row_size_(element_count(row_shape_)),
      rows_(rows) {}
Hdf5Series::Hdf5Series(Hdf5Series&&) noexcept = default;
Hdf5Series& Hdf5Series::operator=(Hdf5Series&&) noexcept = default;
Hdf5Series::~Hdf5Series() { close_or_abandon(dataset_); }

void Hdf5Series::append(double value) {
    if (!row_shape_.empty())
        throw std::invalid_argument(fmt::format("series '{}' in '{}' has rows of {} values, got a scalar",
                                                name_, file_.string(), row_size_));
    append(std::span<const double>(&value, 1));
}

void Hdf5Series::append(std::span<const double> row) {
    const std::string where = fmt::format("HDF5 file '{}', series '{}'", file_.string(), name_);
    if (row.size() != row_size_)
        throw std::invalid_argument(
            fmt::format("{}: row of {} values, {} expected", where, row.size(), row_size_));
    guard_write(where, [&] {
        std::vector<hsize_t> dims{rows_ + 1}, offset{rows_}, count{1};
        for (std::size_t n : row_shape_) {
            dims.push_back(n);
            offset.push_back(0);
            count.push_back(n);
        }
        dataset_->extend(dims.data());
        H5::DataSpace file_space = dataset_->getSpace();
        file_space.selectHyperslab(H5S_SELECT_SET, count.data(), offset.data());
        H5::DataSpace memory_space(static_cast<int>(count.size()), count.data());
        if (row_size_ > 0) dataset_->write(row.data(), H5::PredType::NATIVE_DOUBLE, memory_space, file_space);
        dataset_->flush(H5F_SCOPE_GLOBAL);
    });
    ++rows_;
}

// --- atomic whole-file writes ---------------------------------------------------------------

void write_hdf5_atomic(const std::filesystem::path& target, const std::function<void(Hdf5File&)>& fill) {
    write_atomic(target, [&](const std::filesystem::path& tmp) {
        try {
            Hdf5File file = Hdf5File::create(tmp);
            fill(file);
            file.close();
        } catch (const InputError&) {
            throw;
        } catch (const std::runtime_error& e) {  // the file being written is the temporary one
            throw std::runtime_error(fmt::format("cannot write '{}': {}", target.string(), e.what()));
        }
    });
}

}  // namespace mlf
