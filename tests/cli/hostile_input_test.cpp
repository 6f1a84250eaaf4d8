// Hostile input files given to the `ogsgg` executable: every one must be refused with exit code 1 and
// a message that names the file, promptly, without a crash, a hang or an uncaught exception.
// Each test writes its inputs itself, into its scratch folder, from bytes or from copies of repo files.

#include <array>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/stat.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/util/text.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_files.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using test::copyNamesBeside;
using test::slurp;
using test::writeBytes;

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kTeresaOwl = test::repoPath("ontologies/teresa.owl");
const std::string kModel = test::repoPath("resources/models/embedded.safetensors");
const std::string kDataset = test::repoPath("sample_data/teresa-like/teresa-like.json");
const std::string kNames = test::repoPath("sample_data/teresa-like/teresa-like-names.json");
const std::string kTeresaFolder = test::repoPath("sample_data/teresa-like/teresa");
const std::string kVectors = test::repoPath("resources/vectors/wordnet-250.vec");
const std::string kPredicates =
    R"(["on top of", "below", "in front of", "behind", "next to", "holding", "sitting at", "sitting on"])";

// ---- helpers -------------------------------------------------------------------------------------

/** `text` with the first `from` replaced by `to`; the test fails if `from` is not there. */
std::string replaceFirst(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "\"" << from << "\" not found";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string le16(uint16_t v) { return {static_cast<char>(v & 0xff), static_cast<char>(v >> 8)}; }
std::string le32(uint32_t v) { return le16(static_cast<uint16_t>(v & 0xffff)) + le16(static_cast<uint16_t>(v >> 16)); }
std::string le64(uint64_t v) { return le32(static_cast<uint32_t>(v & 0xffffffffu)) + le32(static_cast<uint32_t>(v >> 32)); }

std::string floatBytes(const std::vector<float>& values) {
  std::string bytes(values.size() * sizeof(float), '\0');
  std::memcpy(bytes.data(), values.data(), bytes.size());  // little-endian hosts, as the formats are
  return bytes;
}

/** A .safetensors file: 8-byte little-endian header length, the JSON header, the data. */
std::string safetensors(const std::string& header, const std::string& data = "") { return le64(header.size()) + header + data; }

/** A version 1.0 .npy file of float32 with the given shape text (written as is) and data. */
std::string npy(const std::string& shapeText, const std::string& data) {
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': " + shapeText + ", }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  return std::string("\x93NUMPY\x01\x00", 8) + le16(static_cast<uint16_t>(header.size())) + header + data;
}

uint32_t crc32(const std::string& bytes) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) c = table[(c ^ b) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

struct ZipEntry {
  std::string name;
  std::string data;
  uint32_t crc;  // as written in the headers: a test may lie
};

/** A zip of stored (uncompressed) entries: local headers with data, the central directory, the end record. */
std::string storedZip(const std::vector<ZipEntry>& entries) {
  std::string zip, directory;
  const std::string time = le16(0), date = le16(0x21);  // 1980-01-01
  for (const ZipEntry& e : entries) {
    const auto size = static_cast<uint32_t>(e.data.size());
    const auto offset = static_cast<uint32_t>(zip.size());
    const std::string common = le16(20) + le16(0) + le16(0) + time + date + le32(e.crc) + le32(size) + le32(size) +
                               le16(static_cast<uint16_t>(e.name.size())) + le16(0);
    zip += le32(0x04034b50) + common + e.name + e.data;
    directory += le32(0x02014b50) + le16(20) + common + le16(0) + le16(0) + le16(0) + le32(0) + le32(offset) + e.name;
  }
  const auto count = static_cast<uint16_t>(entries.size());
  const std::string end = le32(0x06054b50) + le16(0) + le16(0) + le16(count) + le16(count) +
                          le32(static_cast<uint32_t>(directory.size())) + le32(static_cast<uint32_t>(zip.size())) + le16(0);
  return zip + directory + end;
}

struct TimedRun {
  test::CliRun run;
  double seconds = 0;
};

TimedRun timedOgsgg(const std::string& args) {
  const auto start = std::chrono::steady_clock::now();
  TimedRun t{test::ogsgg(args), 0};
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

/** Runs `ogsgg args` and checks the refusal: exit 1, a message naming `file` with `phrase`, no crash text, under 2 s. */
test::CliRun expectRefused(const std::string& args, const std::string& file, const std::string& phrase) {
  SCOPED_TRACE("ogsgg " + args);
  const TimedRun t = timedOgsgg(args);
  EXPECT_EQ(t.run.code, 1) << t.run.out;
  EXPECT_THAT(t.run.out, HasSubstr(file));
  EXPECT_THAT(t.run.out, HasSubstr(phrase));
  EXPECT_THAT(t.run.out, Not(HasSubstr("terminate called")));
  EXPECT_THAT(t.run.out, Not(HasSubstr("json.exception")));
  EXPECT_LT(t.seconds, 2.0 * test::kTimeScale);
  return t.run;
}

// ---- the cases -----------------------------------------------------------------------------------

TEST(HostileInput, Safetensors) {
  const std::string dir = test::scratchDir("hostile-safetensors");
  auto predict = [&](const std::string& model, const std::string& phrase) {
    expectRefused("predict --model " + model + " --test " + kDataset + " -o " + dir + "/out.zip", model, phrase);
  };

  // A header that is JSON but not an object must not be indexed as one.
  writeBytes(dir + "/array.safetensors", safetensors("[1,2,3]"));
  predict(dir + "/array.safetensors", "not a JSON object");

  // A tensor entry that is a number must not be read as {dtype, shape, data_offsets}.
  writeBytes(dir + "/number.safetensors", safetensors(R"({"w": 5})"));
  predict(dir + "/number.safetensors", "is not a JSON object with dtype");

  // Offsets that wrap past 2^64 (begin + 16 bytes = 8) must not read before the data buffer.
  {
    const std::string real = slurp(kModel);
    ASSERT_GE(real.size(), 8u);
    uint64_t headerSize = 0;
    for (int i = 7; i >= 0; --i) headerSize = (headerSize << 8) | static_cast<unsigned char>(real[static_cast<size_t>(i)]);
    ASSERT_LE(8 + headerSize, real.size());
    std::string header = real.substr(8, headerSize);
    const size_t close = header.rfind('}');
    ASSERT_NE(close, std::string::npos);
    header = header.substr(0, close) +
             R"(,"zzz_evil":{"dtype":"F32","shape":[4],"data_offsets":[18446744073709551608,8]}})";
    writeBytes(dir + "/wrapped.safetensors", safetensors(header, real.substr(8 + headerSize)));
    predict(dir + "/wrapped.safetensors", "lies outside the file");
  }

  // A shape whose element count times 4 overflows to the 4 bytes present must not be believed.
  writeBytes(dir + "/numel.safetensors",
             safetensors(R"({"w":{"dtype":"F32","shape":[4611686018427387905],"data_offsets":[0,4]}})", std::string(4, '\0')));
  predict(dir + "/numel.safetensors", "does not fit");

  // A number too large for a double in the header must be a message, not a parser exception.
  writeBytes(dir + "/huge.safetensors",
             safetensors(R"({"w":{"dtype":"F32","shape":[1e400],"data_offsets":[0,4]}})", std::string(4, '\0')));
  predict(dir + "/huge.safetensors", "number out of range");
}

TEST(HostileInput, ImageSizes) {
  const std::string dir = test::scratchDir("hostile-image-sizes");
  const std::string sample = slurp(kDataset);

  // A width of 2^32 must not wrap to 0 in a 32-bit int before predict sizes its buffers.
  const std::string w32 = dir + "/w-2p32.json";
  writeBytes(w32, replaceFirst(sample, "\"w\":640", "\"w\":4294967296"));
  copyNamesBeside(w32);
  expectRefused("predict --model " + kModel + " --test " + w32 + " -o " + dir + "/out.zip", w32, "larger than 1,000,000 pixels");

  // A width of 2^31 must not turn negative in dataset convert.
  const std::string w31 = dir + "/w-2p31.json";
  writeBytes(w31, replaceFirst(sample, "\"w\":640", "\"w\":2147483648"));
  copyNamesBeside(w31);
  expectRefused("dataset convert " + w31 + " -o " + dir + "/converted.json", w31, "larger than 1,000,000 pixels");
}

TEST(HostileInput, JsonNumbersAndFields) {
  const std::string dir = test::scratchDir("hostile-json-numbers");

  // 1e400 as a box value must be refused, not turned into infinity or an exception.
  const std::string box = dir + "/box-1e400.json";
  writeBytes(box, replaceFirst(slurp(kDataset), "\"bb\":[34,242,160,71]", "\"bb\":[34,242,1e400,71]"));
  copyNamesBeside(box);
  expectRefused("dataset stats " + box, box, "too large for a double");

  // 1e400 in a names file likewise.
  const std::string names = dir + "/names-1e400.json";
  {
    std::string text = slurp(kNames);
    const size_t close = text.rfind('}');
    ASSERT_NE(close, std::string::npos);
    writeBytes(names, text.substr(0, close) + ", \"x\": 1e400}\n");
  }
  expectRefused("dataset stats --names " + names + " " + kDataset, names, "too large for a double");

  const std::string evaluate = "evaluate --ontology " + kTeresaOwl + " --test " + kDataset + " --scores ";
  auto scores = [&](const std::string& name, const std::string& image) {
    const std::string path = dir + "/" + name;
    writeBytes(path, "{\"predicates\": " + kPredicates + ", \"images\": [" + image + "]}\n");
    return path;
  };

  // 1e400 as an object count in a score JSON.
  const std::string s1 = scores("scores-1e400.json", R"({"id": 1, "objects": 1e400, "scores": []})");
  expectRefused(evaluate + s1, s1, "too large");

  // An id that is an object must not be read with get<std::string>() (a type_error).
  const std::string s2 = scores("scores-id-object.json", R"({"id": {"a":1}, "objects": 0, "scores": []})");
  expectRefused(evaluate + s2, s2, "is not a string or an integer");

  // A negative object count must not size a table.
  const std::string s3 = scores("scores-negative.json", R"({"id": 1, "objects": -70000, "scores": []})");
  expectRefused(evaluate + s3, s3, "must be an object count");
}

TEST(HostileInput, ScoreZips) {
  const std::string dir = test::scratchDir("hostile-score-zips");
  const std::string evaluate = "evaluate --ontology " + kTeresaOwl + " --test " + kDataset + " --scores ";
  std::vector<float> values(16);
  for (size_t i = 0; i < values.size(); ++i) values[i] = 0.25f * static_cast<float>(i);
  const std::string data = floatBytes(values);
  auto zipOf = [&](const std::string& name, const std::string& entry, const std::string& bytes) {
    const std::string path = dir + "/" + name;
    writeBytes(path, storedZip({{entry, bytes, crc32(bytes)}}));
    return path;
  };

  // A .npy dimension beyond 64 bits must not be parsed into a wrapped size.
  const std::string huge = zipOf("shape-huge.zip", "1.npy", npy("(12345678901234567890123456, 8)", data));
  expectRefused(evaluate + huge, huge, "not a tuple of non-negative integers");

  // A negative .npy dimension must not become a huge unsigned size.
  const std::string negative = zipOf("shape-negative.zip", "1.npy", npy("(-182, 8)", data));
  expectRefused(evaluate + negative, negative, "not a tuple of non-negative integers");

  // A flipped data byte in a stored entry must fail the CRC check, not give silently wrong scores.
  {
    const std::string good = npy("(2, 8)", data);
    std::string bad = good;
    bad[bad.size() - 3] = static_cast<char>(bad[bad.size() - 3] ^ 0x40);
    const std::string path = dir + "/crc.zip";
    writeBytes(path, storedZip({{"1.npy", bad, crc32(good)}}));
    expectRefused(evaluate + path, path, "CRC error");
  }

  // An entry name with a path must not be taken as an image id (or a place to write).
  const std::string dotdot = zipOf("dotdot.zip", "../../1.npy", npy("(2, 8)", data));
  expectRefused(evaluate + dotdot, dotdot, "is not in the zip's root");
}

TEST(HostileInput, Word2Vec) {
  const std::string dir = test::scratchDir("hostile-word2vec");
  const std::string text = slurp(kVectors);
  const size_t firstLine = text.find('\n');
  ASSERT_NE(firstLine, std::string::npos);
  const std::string count = text.substr(0, text.find(' '));  // the shipped file's vector count
  ASSERT_EQ(text.substr(0, firstLine), count + " 250");
  ASSERT_GT(std::stoi(count), 200);

  // A text header claiming 2^62 dimensions must not size an allocation.
  const std::string bigDim = dir + "/dim-2p62.vec";
  writeBytes(bigDim, count + " 4611686018427387904" + text.substr(firstLine));
  expectRefused("vectors check " + bigDim + " --similarity person,chair", bigDim, "cannot hold");

  // A binary file whose header understates the dimension must not be read out of step.
  {
    std::string binary = count + " 10\n";
    size_t pos = firstLine + 1;
    while (pos < text.size()) {
      size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      const std::string line = text.substr(pos, end - pos);
      pos = end + 1;
      if (line.empty()) continue;
      const size_t space = line.find(' ');
      ASSERT_NE(space, std::string::npos) << line;
      std::vector<float> vec;
      const char* p = line.c_str() + space;
      char* next = nullptr;
      for (float v = std::strtof(p, &next); next != p; v = std::strtof(p, &next)) {
        vec.push_back(v);
        p = next;
      }
      ASSERT_EQ(vec.size(), 250u) << line.substr(0, space);
      binary += line.substr(0, space) + " " + floatBytes(vec) + "\n";
    }
    const std::string path = dir + "/dim-understated.bin";
    writeBytes(path, binary);
    expectRefused("vectors check " + path + " --similarity person,chair", path, "is the header's dimension");
  }
}

TEST(HostileInput, TeresaFolders) {
  const std::string dir = test::scratchDir("hostile-teresa");
  auto copyFolder = [&](const std::string& name) {
    const std::string to = dir + "/" + name;
    fs::copy(kTeresaFolder, to, fs::copy_options::recursive);
    return to;
  };

  // A byte that is not UTF-8 in a predicate must not reach the JSON writer (which would throw).
  const std::string utf8 = copyFolder("bad-utf8");
  writeBytes(utf8 + "/relations.txt", replaceFirst(slurp(utf8 + "/relations.txt"), "sitting on", "sitt\xffing on"));
  expectRefused("dataset convert " + utf8 + " -o " + dir + "/out-utf8.json", utf8 + "/relations.txt", "is not UTF-8");

  // A YOLO line with nan must not give a box of NaNs.
  const std::string nan = copyFolder("nan-box");
  writeBytes(nan + "/1.txt", replaceFirst(slurp(nan + "/1.txt"), "3 0.178125 ", "3 nan "));
  expectRefused("dataset convert " + nan + " -o " + dir + "/out-nan.json", nan + "/1.txt", "must be finite");
}

TEST(HostileInput, TrailingData) {
  const std::string dir = test::scratchDir("hostile-trailing");
  const std::string sample = slurp(kDataset);

  // A second JSON document after the dataset's list must not be silently ignored.
  const std::string path = dir + "/two-docs.json";
  writeBytes(path, sample + "\n" + sample);
  copyNamesBeside(path);
  expectRefused("dataset stats " + path, path, "has data after the end");
}

TEST(HostileInput, Ontologies) {
  const std::string dir = test::scratchDir("hostile-ontologies");

  // RDF/XML nested 5,000 elements deep must not overflow the stack of a recursive parser.
  {
    std::string xml =
        "<?xml version=\"1.0\"?>\n"
        "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" xmlns:ex=\"http://ex.org/#\">\n"
        "<rdf:Description rdf:about=\"http://ex.org/#A\">\n";
    for (int i = 0; i < 5000; ++i) xml += "<ex:p rdf:parseType=\"Resource\">";
    for (int i = 0; i < 5000; ++i) xml += "</ex:p>";
    xml += "\n</rdf:Description>\n</rdf:RDF>\n";
    const std::string path = dir + "/deep.owl";
    writeBytes(path, xml);
    expectRefused("ontology info " + path, path, "more than 1000 deep");
  }

  auto importing = [&](const std::string& name, const std::string& iri) {
    const std::string path = dir + "/" + name;
    writeBytes(path,
               "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
               "<http://ex.org/o> a owl:Ontology ; owl:imports <" + iri + "> .\n"
               "<http://ex.org/#A> a owl:Class .\n");
    return path;
  };

  // An import of a device must not be read (it never ends).
  const std::string zero = importing("import-dev-zero.ttl", "file:///dev/zero");
  expectRefused("ontology info " + zero, zero, "not a regular file");

  // An import of a file that is no ontology must be refused without echoing its content.
  const std::string passwd = importing("import-passwd.ttl", "file:///etc/passwd");
  const test::CliRun r = expectRefused("ontology info " + passwd, passwd, "is not an ontology file");
  EXPECT_THAT(r.out, Not(HasSubstr("root:")));

  // An unresolved import must not make the loader parse every big file in the folder to find it.
  {
    const std::string folder = dir + "/big-folder";
    fs::create_directories(folder);
    std::string big;
    big.reserve(31u << 20);
    for (int i = 0; big.size() < (30u << 20); ++i)
      big += "<http://x/s" + std::to_string(i) + "> <http://x/p> <http://x/o" + std::to_string(i) + "> .\n";
    writeBytes(folder + "/big.ttl", big);
    const std::string mainFile = folder + "/main.ttl";
    writeBytes(mainFile,
               "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
               "<http://ex.org/o> a owl:Ontology ; owl:imports <http://nowhere.example/missing-ontology> .\n"
               "<http://ex.org/#A> a owl:Class .\n");
    SCOPED_TRACE("ogsgg ontology info " + mainFile);
    const TimedRun t = timedOgsgg("ontology info " + mainFile);
    EXPECT_EQ(t.run.code, 0) << t.run.out;
    EXPECT_THAT(t.run.out, HasSubstr("missing-ontology"));
    EXPECT_THAT(t.run.out, HasSubstr("could not be resolved offline"));
    EXPECT_THAT(t.run.out, Not(HasSubstr("terminate called")));
    EXPECT_LT(t.seconds, 2.0 * test::kTimeScale);
    fs::remove(folder + "/big.ttl");  // 30 MB: not left behind in /tmp
  }
}

TEST(HostileInput, ImageIds) {
  const std::string dir = test::scratchDir("hostile-image-ids");
  const std::string sample = slurp(kDataset);

  // Two images with one id must not overwrite each other's entry in the prediction zip.
  const std::string dup = dir + "/dup-ids.json";
  writeBytes(dup, replaceFirst(sample, "{\"id\":2,", "{\"id\":1,"));
  copyNamesBeside(dup);
  expectRefused("predict --model " + kModel + " --test " + dup + " -o " + dir + "/out-dup.zip", dup, "ids must be unique");
  expectRefused("dataset stats " + dup, dup, "ids must be unique");

  // An id with a slash must not become a path inside (or outside) the zip. The id is fine in the dataset;
  // it is the zip that cannot hold it, so the message names the zip (and the id).
  const std::string slash = dir + "/slash-id.json";
  writeBytes(slash, replaceFirst(sample, "{\"id\":1,", "{\"id\":\"a/b\","));
  copyNamesBeside(slash);
  expectRefused("predict --model " + kModel + " --test " + slash + " -o " + dir + "/out-slash.zip", dir + "/out-slash.zip",
                "image id \"a/b\" cannot name a zip entry");
}

TEST(HostileInput, SpecialFiles) {
  const std::string dir = test::scratchDir("hostile-special-files");

  // A device as --classes must not be read forever.
  expectRefused("ontology constraints " + kTeresaOwl + " --classes /dev/zero", "/dev/zero", "not a regular file");

  // A FIFO as --names must not block the open (nobody ever writes to it).
  const std::string fifo = dir + "/names-fifo.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  expectRefused("dataset stats --names " + fifo + " " + kDataset, fifo, "not a regular file");
}

}  // namespace
}  // namespace ogsgg
