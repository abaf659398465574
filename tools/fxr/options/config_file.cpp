#include "options/config_file.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdint>
#include <map>
#include <sstream>
#include <vector>

#include "fxr/host_sim/atomic_file.hpp"
#include "fxr/host_sim/result.hpp"

#include "options/cli_text.hpp"

namespace fxr::tools {
namespace {

/// The longest echo of a value or message from the file in an error.
constexpr std::size_t kEchoBytes = 200;

std::string trimmed(std::string_view s) {
  const char* space = " \t\r\n\v\f";
  const size_t b = s.find_first_not_of(space);
  if (b == std::string_view::npos) {
    return "";
  }
  return std::string(s.substr(b, s.find_last_not_of(space) - b + 1));
}

std::string unquoted(std::string s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) {
    return s.substr(1, s.size() - 2);
  }
  return s;
}

/// One key line of the file as CLI11's reader splits it, for what the reader does not say:
/// the line number, whether the line had '=', and keys given twice.
struct KeyLine {
  std::string name;
  size_t line = 0;
  bool has_value = false;
};

/// The key lines of `text`, or false with `error` on a line CLI11 would skip or read as a
/// section (a typo there would be lost without a word).
bool scan_key_lines(std::string_view text, const std::string& source, std::vector<KeyLine>* keys,
                    std::string* error) {
  std::istringstream in{std::string(text)};
  size_t line_no = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    const std::string line = trimmed(raw);
    const std::string where = host_sim::echo_path(source) + ":" + std::to_string(line_no) + ": ";
    if (line.empty() || line[0] == '#' || line[0] == ';') {
      continue;
    }
    if (line.front() == '[' && line.back() == ']') {
      *error = where + "sections (" + host_sim::echo_input(line, kEchoBytes) +
               ") are not used: the keys are the command's options, at the top level";
      return false;
    }
    KeyLine key;
    key.line = line_no;
    const size_t eq = line.find('=');
    key.has_value = eq != std::string::npos;
    key.name = unquoted(trimmed(line.substr(0, key.has_value ? eq : line.find('#'))));
    if (key.name.empty() || line.size() < 3) {  // CLI11 skips lines shorter than 3
      *error =
          where + "expected 'key = value', got '" + host_sim::echo_input(line, kEchoBytes) + "'";
      return false;
    }
    for (const KeyLine& k : *keys) {
      if (k.name == key.name) {
        *error = where + "key '" + host_sim::echo_input(key.name, kEchoBytes) +
                 "' given twice (first on line " + std::to_string(k.line) + ")";
        return false;
      }
    }
    // CLI11 reads a value "[..." as an array, continued over the lines up to a ']' (and to
    // the end of the file when there is none, the keys between swallowed). Every key here
    // takes one value, so an array is refused where it starts.
    std::string value = key.has_value ? trimmed(line.substr(eq + 1)) : "";
    if (!value.empty() && value.front() == '[') {
      *error = where + host_sim::echo_input(key.name, kEchoBytes) +
               ": a list ('[...') is not a value here: every key takes one value (quote a value "
               "that starts with '[')";
      return false;
    }
    keys->push_back(key);
  }
  return true;
}

/// CLI11's "--frames: Value 0 not in range 1 to 100000" as "frames: Value 0 ...", and a
/// validator's own "rotate: '45' is not ..." as it is.
std::string option_message(const std::string& key, std::string message) {
  const std::string cli11_prefix = "--" + key + ": ";
  if (message.rfind(cli11_prefix, 0) == 0) {
    message.erase(0, cli11_prefix.size());
  }
  if (message.rfind(key + ":", 0) != 0) {
    message = key + ": " + message;
  }
  return host_sim::echo_input(message, kEchoBytes);
}

}  // namespace

bool apply_config_text(CLI::App* cmd, std::string_view text, const std::string& source,
                       std::string* error) {
  std::vector<KeyLine> key_lines;
  if (!scan_key_lines(text, source, &key_lines, error)) {
    return false;
  }
  // The keys: the long names of the options the file may set (not --help, not --config).
  std::map<std::string, CLI::Option*> options;
  std::vector<std::string> names;
  for (CLI::Option* opt : cmd->get_options()) {
    if (!opt->get_configurable()) {
      continue;
    }
    for (const std::string& name : opt->get_lnames()) {
      options[name] = opt;
      names.push_back(name);
    }
  }
  // CLI11 reads the values: quotes, inline comments. A value is never split into several
  // (no separator but '\n', which a value cannot hold): every option here takes one.
  CLI::ConfigTOML reader;
  reader.arrayDelimiter('\n');
  std::istringstream in{std::string(text)};
  std::vector<CLI::ConfigItem> items;
  try {
    items = reader.from_config(in);
  } catch (const CLI::Error& e) {
    *error = host_sim::echo_path(source) + ": " + host_sim::echo_input(e.what(), kEchoBytes);
    return false;
  }
  std::vector<CLI::Option*> applied;
  for (const CLI::ConfigItem& item : items) {
    const auto at = std::find_if(key_lines.begin(), key_lines.end(),
                                 [&](const KeyLine& k) { return k.name == item.fullname(); });
    const std::string where =
        host_sim::echo_path(source) +
        (at == key_lines.end() ? std::string() : ":" + std::to_string(at->line)) + ": ";
    const std::string key = host_sim::echo_input(item.fullname(), kEchoBytes);
    const auto found = item.parents.empty() ? options.find(item.name) : options.end();
    if (found == options.end()) {
      const std::string near = nearest_name(item.fullname(), names);
      if (!near.empty()) {
        *error = where;
        error->append("unknown key '").append(key).append("'; did you mean '").append(near);
        error->append("'?");
      } else {
        std::string known;
        for (const std::string& n : names) {
          known += (known.empty() ? "" : ", ") + n;
        }
        *error = where;
        error->append("unknown key '").append(key).append("' (known: ").append(known).append(")");
      }
      return false;
    }
    CLI::Option* opt = found->second;
    if (opt->count() > 0) {
      continue;  // given on the command line, which wins
    }
    const bool has_value = at == key_lines.end() || at->has_value;
    const std::string value = item.inputs.size() == 1 ? item.inputs[0] : std::string();
    if (item.inputs.size() != 1) {
      *error = where + key + ": one value expected";
      return false;
    }
    try {
      if (opt->get_expected_min() == 0) {  // a flag: `key = true`, `key = false`, or `key`
        if (has_value && value != "true" && value != "false") {
          *error = where + key + ": '" + host_sim::echo_input(value, kEchoBytes) +
                   "' is not true or false";
          return false;
        }
        if (has_value && value == "false") {
          continue;  // every flag is off unless given
        }
        opt->add_result(opt->get_flag_value(item.name, "true"));
      } else {
        if (!has_value) {
          *error = where;
          error->append("expected '").append(key).append(" = value', got '").append(key);
          error->append("' alone");
          return false;
        }
        if (value.empty()) {
          *error = where + key + ": empty value";
          return false;
        }
        opt->add_result(value);
      }
      opt->run_callback();  // the option's checks, then its effect
    } catch (const CLI::Error& e) {
      *error = where + option_message(item.name, e.what());
      return false;
    }
    applied.push_back(opt);
  }
  // The combinations the command refuses (CLI11 checked the command line's alone).
  for (CLI::Option* opt : applied) {
    for (const CLI::Option* other : opt->get_excludes()) {
      if (other->count() > 0) {
        *error =
            host_sim::echo_path(source) + ": " + opt->get_name() + " excludes " + other->get_name();
        return false;
      }
    }
    for (const CLI::Option* other : opt->get_needs()) {
      if (other->count() == 0) {
        *error =
            host_sim::echo_path(source) + ": " + opt->get_name() + " needs " + other->get_name();
        return false;
      }
    }
  }
  return true;
}

bool apply_config_file(CLI::App* cmd, const std::string& path, std::string* error) {
  // A regular file only (a FIFO would block, a folder read as empty, /dev/zero never end),
  // read up to the limit and no further.
  std::vector<uint8_t> bytes;
  const host_sim::Result s =
      host_sim::read_file(path, &bytes, kMaxConfigFileBytes, "a config file");
  if (!s.ok()) {
    *error = s.message();
    return false;
  }
  return apply_config_text(
      cmd, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path,
      error);
}

}  // namespace fxr::tools
