#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <map>
#include <regex>
#include <set>

#include "IoTestSupport.hpp"
#include "core/Error.hpp"
#include "io/ParticleFile.hpp"
#include "io/TimeFolderWriter.hpp"

using namespace sph;
using namespace sph::test;
namespace fs = std::filesystem;

namespace {

// Expects f to throw a FatalError whose message contains every one of the words.
template <class F>
void expectFatal(F&& f, const std::vector<std::string>& words) {
  try {
    f();
    ADD_FAILURE() << "no FatalError thrown";
  } catch (const FatalError& e) {
    for (const auto& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
  }
}

// Opens an existing file read-write with the HDF5 C API (for damaging it on purpose).
struct H5File {
  hid_t id;
  explicit H5File(const fs::path& p, unsigned mode = H5F_ACC_RDWR)
      : id(H5Fopen(p.c_str(), mode, H5P_DEFAULT)) {
    EXPECT_GE(id, 0) << p;
  }
  ~H5File() { H5Fclose(id); }
};

void replaceDataset(const fs::path& p, const std::string& name, hid_t type, std::vector<hsize_t> dims) {
  H5File f(p);
  ASSERT_GE(H5Ldelete(f.id, name.c_str(), H5P_DEFAULT), 0);
  hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  hid_t d = H5Dcreate2(f.id, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  H5Dclose(d);
  H5Sclose(space);
}

}  // namespace

TEST(ParticleFile, RoundTripIsBitwise) {
  TempDir tmp;
  const ParticleStore ps = randomStore(1000, 7);
  writeParticleFile(tmp / "particles.h5", ps);
  const ParticleStore back = readParticleFile(tmp / "particles.h5");
  ASSERT_EQ(back.size(), 1000u);
  expectSameBits(ps, back);
  EXPECT_TRUE(std::isnan(back.x[4]));
  EXPECT_TRUE(std::signbit(back.x[0]) && back.x[0] == 0.0);
  EXPECT_EQ(back.id[0] >> 63, 1u);
  EXPECT_EQ(back.groupNames, (std::vector<std::string>{"fluid", "walls", "paddle 1 (äöü)"}));
  EXPECT_EQ(back.dimension, 2);
  EXPECT_EQ(back.timeIndex, 1234567890123LL);
  EXPECT_EQ(std::memcmp(&back.time, &ps.time, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&back.dx, &ps.dx, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&back.h, &ps.h, sizeof(double)), 0);
}

TEST(ParticleFile, LayoutIsAsDesigned) {
  TempDir tmp;
  const ParticleStore ps = randomStore(17);
  writeParticleFile(tmp / "p.h5", ps);
  H5File f(tmp / "p.h5", H5F_ACC_RDONLY);
  struct Expect {
    const char* name;
    H5T_class_t cls;
    std::size_t size;
    int rank;
  };
  const std::vector<Expect> expected{{"position", H5T_FLOAT, 8, 2},
                                     {"velocity", H5T_FLOAT, sizeof(real), 2},
                                     {"density", H5T_FLOAT, sizeof(real), 1},
                                     {"pressure", H5T_FLOAT, sizeof(real), 1},
                                     {"mass", H5T_FLOAT, sizeof(real), 1},
                                     {"id", H5T_INTEGER, 8, 1},
                                     {"type", H5T_INTEGER, 1, 1},
                                     {"group", H5T_INTEGER, 2, 1},
                                     {"nut", H5T_FLOAT, sizeof(real), 1},
                                     {"vorticity", H5T_FLOAT, sizeof(real), 1}};
  for (const auto& e : expected) {
    hid_t d = H5Dopen2(f.id, e.name, H5P_DEFAULT);
    ASSERT_GE(d, 0) << e.name;
    hid_t t = H5Dget_type(d), s = H5Dget_space(d);
    EXPECT_EQ(H5Tget_class(t), e.cls) << e.name;
    EXPECT_EQ(H5Tget_size(t), e.size) << e.name;
    if (e.cls == H5T_INTEGER) {
      EXPECT_EQ(H5Tget_sign(t), H5T_SGN_NONE) << e.name;
    }
    hsize_t dims[2] = {0, 0};
    EXPECT_EQ(H5Sget_simple_extent_dims(s, dims, nullptr), e.rank) << e.name;
    EXPECT_EQ(dims[0], 17u) << e.name;
    if (e.rank == 2) {
      EXPECT_EQ(dims[1], 3u) << e.name;
    }
    H5Tclose(t);
    H5Sclose(s);
    H5Dclose(d);
  }
  for (const char* a : {"time", "timeIndex", "dimension", "dx", "h", "groupNames", "formatVersion"})
    EXPECT_GT(H5Aexists(f.id, a), 0) << a;
  int version = 0;
  hid_t a = H5Aopen(f.id, "formatVersion", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_INT, &version);
  H5Aclose(a);
  EXPECT_EQ(version, 1);
  // The datasets are interleaved rows: position row 5 is (x5, y5, z5).
  std::vector<double> pos(17 * 3);
  hid_t d = H5Dopen2(f.id, "position", H5P_DEFAULT);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, pos.data());
  H5Dclose(d);
  EXPECT_EQ(pos[15], ps.x[5]);
  EXPECT_EQ(pos[16], ps.y[5]);
  EXPECT_EQ(pos[17], ps.z[5]);
}

TEST(ParticleFile, EmptyStore) {
  TempDir tmp;
  ParticleStore ps;
  ps.addField("nut");
  ps.time = 2.5;
  writeParticleFile(tmp / "empty.h5", ps);
  const ParticleStore back = readParticleFile(tmp / "empty.h5");
  EXPECT_EQ(back.size(), 0u);
  EXPECT_TRUE(back.hasField("nut"));
  EXPECT_TRUE(back.groupNames.empty());
  EXPECT_EQ(back.time, 2.5);
  const ParticleFileInfo info = readParticleFileInfo(tmp / "empty.h5");
  EXPECT_EQ(info.size, 0u);
  EXPECT_EQ(info.fields, std::vector<std::string>{"nut"});
}

TEST(ParticleFile, InfoWithoutReadingData) {
  TempDir tmp;
  writeParticleFile(tmp / "p.h5", randomStore(33));
  const ParticleFileInfo info = readParticleFileInfo(tmp / "p.h5");
  EXPECT_EQ(info.size, 33u);
  EXPECT_EQ(info.timeIndex, 1234567890123LL);
  EXPECT_EQ(info.dimension, 2);
  EXPECT_EQ(info.formatVersion, particleFormatVersion);
  EXPECT_EQ(info.realPrecision, static_cast<int>(sizeof(real)));
  EXPECT_EQ(info.fields, (std::vector<std::string>{"nut", "vorticity"}));
}

TEST(ParticleFile, MissingFileNamesIt) {
  TempDir tmp;
  expectFatal([&] { readParticleFile(tmp / "nothere.h5"); }, {(tmp / "nothere.h5").string(), "no such file"});
  touch(tmp / "garbage.h5", "this is not HDF5");
  expectFatal([&] { readParticleFile(tmp / "garbage.h5"); }, {"garbage.h5", "HDF5"});
}

TEST(ParticleFile, MissingDatasetNamesFileAndDataset) {
  TempDir tmp;
  const fs::path p = tmp / "p.h5";
  writeParticleFile(p, randomStore(10));
  {
    H5File f(p);
    ASSERT_GE(H5Ldelete(f.id, "density", H5P_DEFAULT), 0);
  }
  expectFatal([&] { readParticleFile(p); }, {p.string(), "'density'", "missing"});
}

TEST(ParticleFile, WrongShapeOrTypeNamesDataset) {
  TempDir tmp;
  const fs::path p = tmp / "p.h5";
  writeParticleFile(p, randomStore(10));
  replaceDataset(p, "mass", H5T_IEEE_F64LE, {11});
  expectFatal([&] { readParticleFile(p); }, {p.string(), "'mass'", "11", "expected 10"});

  writeParticleFile(p, randomStore(10));
  replaceDataset(p, "velocity", H5T_IEEE_F64LE, {10, 2});
  expectFatal([&] { readParticleFile(p); }, {"'velocity'", "10x2"});

  writeParticleFile(p, randomStore(10));
  replaceDataset(p, "id", H5T_STD_I32LE, {10});
  expectFatal([&] { readParticleFile(p); }, {"'id'", "int32", "uint64"});

  writeParticleFile(p, randomStore(10));
  replaceDataset(p, "nut", H5T_IEEE_F64LE, {9});
  expectFatal([&] { readParticleFile(p); }, {"'nut'", "expected 10"});

  writeParticleFile(p, randomStore(10));
  {
    H5File f(p);
    ASSERT_GE(H5Adelete(f.id, "time"), 0);
  }
  expectFatal([&] { readParticleFile(p); }, {p.string(), "'time'"});
}

TEST(ParticleFile, ExtraDatasetsThatAreNotFieldsAreIgnored) {
  TempDir tmp;
  const fs::path p = tmp / "p.h5";
  writeParticleFile(p, randomStore(10));
  {
    H5File f(p);
    hsize_t dims[1] = {10};
    hid_t space = H5Screate_simple(1, dims, nullptr);
    hid_t d = H5Dcreate2(f.id, "flags", H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(d);
    hid_t g = H5Gcreate2(f.id, "extras", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(g);
    H5Sclose(space);
  }
  const ParticleStore back = readParticleFile(p);
  EXPECT_EQ(back.fields().size(), 2u);
  EXPECT_FALSE(back.hasField("flags"));
}

TEST(ParticleFile, ReadsFixedLengthGroupNames) {
  TempDir tmp;
  const fs::path p = tmp / "p.h5";
  writeParticleFile(p, randomStore(3));
  {
    H5File f(p);
    ASSERT_GE(H5Adelete(f.id, "groupNames"), 0);
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 8);
    H5Tset_strpad(type, H5T_STR_NULLPAD);
    hsize_t dims[1] = {3};
    hid_t space = H5Screate_simple(1, dims, nullptr);
    hid_t a = H5Acreate2(f.id, "groupNames", type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char data[24] = "fluid\0\0\0wallsABCpaddle";  // "wallsABC" fills all 8 bytes
    H5Awrite(a, type, data);
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
  }
  EXPECT_EQ(readParticleFile(p).groupNames, (std::vector<std::string>{"fluid", "wallsABC", "paddle"}));
}

TEST(ParticleFile, RejectsBadFields) {
  TempDir tmp;
  ParticleStore ps = randomStore(4);
  ps.addField("density");
  expectFatal([&] { writeParticleFile(tmp / "p.h5", ps); }, {"density"});
  ParticleStore q = randomStore(4);
  q.field("nut").resize(3);
  expectFatal([&] { writeParticleFile(tmp / "q.h5", q); }, {"nut", "3"});
}

// ---------------------------------------------------------------- XDMF

namespace {

struct XdmfItem {
  std::string dims, numberType, precision, file, dataset;
};

std::string attr(const std::string& tag, const std::string& key) {
  const std::regex re("\\b" + key + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(tag, m, re) ? m[1].str() : "";
}

std::vector<XdmfItem> dataItems(const std::string& xml) {
  std::vector<XdmfItem> out;
  const std::regex re("<DataItem([^>]*)>([^<]*)</DataItem>");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), re); it != std::sregex_iterator(); ++it) {
    XdmfItem item;
    const std::string tag = (*it)[1].str(), text = (*it)[2].str();
    item.dims = attr(tag, "Dimensions");
    item.numberType = attr(tag, "NumberType");
    item.precision = attr(tag, "Precision");
    EXPECT_EQ(attr(tag, "Format"), "HDF");
    const auto colon = text.find(":/");
    EXPECT_NE(colon, std::string::npos) << text;
    item.file = text.substr(0, colon);
    item.dataset = text.substr(colon + 2);
    out.push_back(item);
  }
  return out;
}

// Checks that every DataItem names a dataset of the file with the stated shape and number type.
void checkItemsAgainstHdf5(const std::vector<XdmfItem>& items, const fs::path& base) {
  for (const auto& item : items) {
    SCOPED_TRACE(item.file + ":/" + item.dataset);
    H5File f(base / item.file, H5F_ACC_RDONLY);
    hid_t d = H5Dopen2(f.id, item.dataset.c_str(), H5P_DEFAULT);
    ASSERT_GE(d, 0);
    hid_t t = H5Dget_type(d), s = H5Dget_space(d);
    hsize_t dims[2] = {0, 0};
    const int rank = H5Sget_simple_extent_dims(s, dims, nullptr);
    std::string dimsText = std::to_string(dims[0]);
    if (rank == 2) {
      dimsText += ' ';
      dimsText += std::to_string(dims[1]);
    }
    EXPECT_EQ(item.dims, dimsText);
    EXPECT_EQ(item.precision, std::to_string(H5Tget_size(t)));
    const H5T_class_t cls = H5Tget_class(t);
    if (item.numberType == "Float") {
      EXPECT_EQ(cls, H5T_FLOAT);
    } else {
      EXPECT_EQ(cls, H5T_INTEGER);
      EXPECT_EQ(H5Tget_sign(t), H5T_SGN_NONE);
      const std::map<std::string, std::string> sizes{{"UChar", "1"}, {"UShort", "2"}, {"UInt", "8"}};
      ASSERT_TRUE(sizes.count(item.numberType)) << item.numberType;
      EXPECT_EQ(sizes.at(item.numberType), item.precision);
    }
    H5Tclose(t);
    H5Sclose(s);
    H5Dclose(d);
  }
}

}  // namespace

TEST(Xdmf, SideCarMatchesTheHdf5File) {
  TempDir tmp;
  const ParticleStore ps = randomStore(25);
  writeParticleFile(tmp / "particles.h5", ps);
  writeXdmf(tmp / "particles.xmf", "particles.h5", ps);
  const std::string xml = readText(tmp / "particles.xmf");
  EXPECT_NE(xml.find("<Xdmf Version=\"3.0\""), std::string::npos);
  EXPECT_NE(xml.find("TopologyType=\"Polyvertex\" NumberOfElements=\"25\""), std::string::npos);
  EXPECT_NE(xml.find("<Geometry GeometryType=\"XYZ\">"), std::string::npos);
  EXPECT_NE(xml.find("<Time Value=\"0.30000000000000004\"/>"), std::string::npos);
  const auto items = dataItems(xml);
  ASSERT_EQ(items.size(), 10u);  // position, 7 standard attributes, 2 optional fields
  EXPECT_EQ(items[0].dataset, "position");
  std::set<std::string> names;
  for (const auto& i : items) names.insert(i.dataset);
  EXPECT_EQ(names, (std::set<std::string>{"position", "velocity", "density", "pressure", "mass", "id", "type",
                                          "group", "nut", "vorticity"}));
  checkItemsAgainstHdf5(items, tmp.path());

  const std::regex attrRe("<Attribute Name=\"([^\"]*)\" AttributeType=\"([^\"]*)\"");
  std::map<std::string, std::string> kinds;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), attrRe); it != std::sregex_iterator(); ++it)
    kinds[(*it)[1].str()] = (*it)[2].str();
  EXPECT_EQ(kinds.size(), 9u);
  EXPECT_EQ(kinds["velocity"], "Vector");
  EXPECT_EQ(kinds["nut"], "Scalar");
  EXPECT_EQ(kinds["id"], "Scalar");
}

TEST(Xdmf, TemporalCollectionOfTheTimeFolders) {
  TempDir tmp;
  const fs::path c = tmp / "case";
  ParticleStore a = randomStore(5), b = randomStore(8);
  b.removeField("vorticity");
  writeTimeFolder(c / "0", a);
  writeTimeFolder(c / "0.05", b);
  writeTimeFolder(c / "1e-3", b);
  touch(c / ".tmp.0.1.999" / "particles.h5");  // a writer's temporary: not a time
  touch(c / "constant" / "particles.h5");
  writeTemporalXdmf(c);
  const std::string xml = readText(c / "particles.xmf");
  EXPECT_NE(xml.find("<Xdmf Version=\"3.0\""), std::string::npos);
  EXPECT_NE(xml.find("GridType=\"Collection\" CollectionType=\"Temporal\""), std::string::npos);
  const std::regex timeRe("<Time Value=\"([^\"]*)\"/>");
  std::vector<std::string> times;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), timeRe); it != std::sregex_iterator(); ++it)
    times.push_back((*it)[1].str());
  EXPECT_EQ(times, (std::vector<std::string>{"0", "1e-3", "0.05"}));
  const auto items = dataItems(xml);
  EXPECT_EQ(items.size(), 10u + 9u + 9u);
  std::set<std::string> files;
  for (const auto& i : items) files.insert(i.file);
  EXPECT_EQ(files, (std::set<std::string>{"0/particles.h5", "0.05/particles.h5", "1e-3/particles.h5"}));
  checkItemsAgainstHdf5(items, c);
  EXPECT_NE(xml.find("NumberOfElements=\"8\""), std::string::npos);
}
