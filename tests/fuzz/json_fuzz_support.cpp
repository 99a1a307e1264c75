#include "json_fuzz_support.h"

#include <fcntl.h>
#include <unistd.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <QStringList>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>
#include <vector>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace cranelab::fuzz {
namespace {

/// A private directory in $CRANELAB_FUZZ_TMPDIR (run_fuzz.sh makes one in /dev/shm and
/// removes it, also after a crash), else /dev/shm, $TMPDIR or /tmp; removed at exit.
std::string makeDirectory() {
  std::vector<std::string> bases;
  if (const char* t = std::getenv("CRANELAB_FUZZ_TMPDIR")) bases.emplace_back(t);
  bases.emplace_back("/dev/shm");
  if (const char* t = std::getenv("TMPDIR")) bases.emplace_back(t);
  bases.emplace_back("/tmp");
  for (const std::string& base : bases) {
    std::string pattern = base + "/cranelab-fuzz-XXXXXX";
    if (::mkdtemp(pattern.data()) != nullptr) {
      static std::string removed_at_exit;
      removed_at_exit = pattern;
      std::atexit([] {
        std::error_code ignored;
        std::filesystem::remove_all(removed_at_exit, ignored);
      });
      return pattern;
    }
  }
  std::fprintf(stderr, "json fuzz: cannot create a directory in /dev/shm, $TMPDIR or /tmp\n");
  std::exit(2);
}

}  // namespace

const std::string& writeInputFile(const char* target, const std::uint8_t* data, std::size_t size) {
  static const std::string path = makeDirectory() + "/input.json";
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) finding(target, "harness: cannot write " + path + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n <= 0) finding(target, "harness: cannot write " + path + ": " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return path;
}

bool throughFile(const std::uint8_t* data, std::size_t size) {
  static const unsigned long every = [] {
    const char* text = std::getenv("CRANELAB_FUZZ_FILE_EVERY");
    const unsigned long n = text != nullptr ? std::strtoul(text, nullptr, 10) : 8;
    return n == 0 ? 1 : n;
  }();
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a: the same inputs every run
  for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 0x100000001b3ull;
  return h % every == 0;
}

namespace {

// Field names of both file formats; renaming to or adding one of them reaches the
// loaders' checks for duplicates, wrong types and unknown keys.
const char* const kKeys[] = {"lambda1",
                             "lambda2",
                             "lambda3",
                             "alpha",
                             "K",
                             "comment",
                             "name",
                             "motor_x",
                             "motor_theta",
                             "trolley_mass_kg",
                             "payload_mass_kg",
                             "jib_inertia_kgm2",
                             "payload_inertia_kgm2",
                             "cable_length_m",
                             "gravity_m_per_s2",
                             "viscous_x_Ns_per_m",
                             "viscous_theta_Nms_per_rad",
                             "viscous_alpha_Nms_per_rad",
                             "viscous_beta_Nms_per_rad",
                             "coulomb_x_N",
                             "coulomb_theta_Nm",
                             "gear_ratio",
                             "efficiency",
                             "torque_constant_Nm_per_A",
                             "pulley_radius_m",
                             "armature_resistance_ohm",
                             "amplifier_gain",
                             "lamda1",
                             ""};

// Doubles at the edges: zero of both signs, subnormals, the largest finite values,
// integers beyond 2^53, values just inside and outside (0, 1].
const double kNumbers[] = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           0.5,
                           1.0000000000000002,
                           1e-320,
                           -1e-320,
                           5e-324,
                           1e308,
                           -1e308,
                           1.7976931348623157e308,
                           9007199254740993.0,
                           1e16,
                           2.0,
                           1e-9,
                           0.9999999999999999,
                           -1e-300,
                           4.0,
                           275.0};

// Text no QJsonValue can produce: overflow, underflow, forms JSON does not allow.
const char* const kNumberTexts[] = {"1e309",    "-1e309",
                                    "1e-400",   "123456789e999",
                                    "-0",       "0.0e-99999999",
                                    "1E+308",   "NaN",
                                    "Infinity", "0x10",
                                    "01",       "1.",
                                    ".5",       "+1",
                                    "1e",       "-"};

QJsonValue randomValue(std::mt19937& rng, int depth) {
  switch (rng() % 9) {
    case 0:
      return QJsonValue::Null;
    case 1:
      return bool(rng() % 2);
    case 2:
      return QString::fromLatin1(kKeys[rng() % std::size(kKeys)]);
    case 3:
    case 4: {
      QJsonArray a;
      const int n = rng() % 4 == 0 ? int(rng() % 4) : 2;
      for (int i = 0; i < n; ++i)
        a.append(depth > 0 && rng() % 4 == 0 ? randomValue(rng, depth - 1)
                                             : QJsonValue(kNumbers[rng() % std::size(kNumbers)]));
      return a;
    }
    case 5:
      if (depth > 0) {
        QJsonObject o;
        o.insert(kKeys[rng() % std::size(kKeys)], randomValue(rng, depth - 1));
        return o;
      }
      [[fallthrough]];
    default:
      return kNumbers[rng() % std::size(kNumbers)];
  }
}

/// One structural change somewhere in `o` (recursing into nested objects and arrays).
void mutateObject(QJsonObject& o, std::mt19937& rng, int depth) {
  const QStringList keys = o.keys();
  const QString key = keys.isEmpty() ? QString() : keys[rng() % keys.size()];
  const int op = rng() % 6;
  if (keys.isEmpty() || op == 0) {
    o.insert(kKeys[rng() % std::size(kKeys)], randomValue(rng, 1));
  } else if (op == 1) {
    o.remove(key);
  } else if (op == 2) {  // rename
    const QJsonValue v = o.take(key);
    o.insert(kKeys[rng() % std::size(kKeys)], v);
  } else if (op == 3 && depth > 0 && o.value(key).isObject()) {
    QJsonObject inner = o.value(key).toObject();
    mutateObject(inner, rng, depth - 1);
    o.insert(key, inner);
  } else if (op == 4 && o.value(key).isArray()) {
    QJsonArray a = o.value(key).toArray();
    if (!a.isEmpty() && rng() % 3 != 0)
      a[rng() % a.size()] = randomValue(rng, 0);
    else if (rng() % 2 == 0 && !a.isEmpty())
      a.removeAt(rng() % a.size());
    else
      a.append(randomValue(rng, 0));
    o.insert(key, a);
  } else {
    o.insert(key, randomValue(rng, 1));
  }
}

/// Replaces the n-th number in the text with one of kNumberTexts.
QByteArray replaceNumberText(const QByteArray& text, std::mt19937& rng) {
  std::vector<std::pair<qsizetype, qsizetype>> numbers;  // start, length
  for (qsizetype i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if ((c >= '0' && c <= '9') || c == '-') {
      qsizetype j = i;
      while (j < text.size() && std::strchr("0123456789+-.eE", text[j]) != nullptr) ++j;
      numbers.emplace_back(i, j - i);
      i = j;
    } else if (c == '"') {  // skip strings
      for (++i; i < text.size() && text[i] != '"'; ++i)
        if (text[i] == '\\') ++i;
    }
  }
  if (numbers.empty()) return text;
  const auto [start, length] = numbers[rng() % numbers.size()];
  QByteArray out = text;
  out.replace(start, length, kNumberTexts[rng() % std::size(kNumberTexts)]);
  return out;
}

/// Duplicates the first member of the top-level object ("K":[..],"K":[..]).
QByteArray duplicateFirstMember(const QByteArray& text) {
  const qsizetype open = text.indexOf('{');
  const qsizetype comma = text.indexOf(',', open);
  if (open < 0 || comma < 0) return text;
  const QByteArray member = text.mid(open + 1, comma - open - 1);
  if (member.contains('{') || member.contains('[') != member.contains(']')) return text;
  QByteArray out = text;
  out.insert(comma + 1, member + ",");
  return out;
}

}  // namespace
}  // namespace cranelab::fuzz

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned int seed) {
  using namespace cranelab::fuzz;
  std::mt19937 rng(seed);
  if (rng() % 2 == 0) return LLVMFuzzerMutate(data, size, max_size);
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(bytesOf(data, size), &error);
  if (error.error != QJsonParseError::NoError || !doc.isObject())
    return LLVMFuzzerMutate(data, size, max_size);
  QJsonObject root = doc.object();
  const int changes = 1 + int(rng() % 3);
  for (int i = 0; i < changes; ++i) mutateObject(root, rng, 2);
  QByteArray text =
      QJsonDocument(root).toJson(rng() % 2 ? QJsonDocument::Compact : QJsonDocument::Indented);
  if (rng() % 3 == 0) text = replaceNumberText(text, rng);
  if (rng() % 8 == 0) text = duplicateFirstMember(text);
  if (static_cast<std::size_t>(text.size()) > max_size)
    return LLVMFuzzerMutate(data, size, max_size);
  std::memcpy(data, text.constData(), static_cast<std::size_t>(text.size()));
  return static_cast<std::size_t>(text.size());
}
