// Template files with named placeholders (@NAME@): filling is strict, so an
// unknown placeholder in a template or a value without a placeholder is an error.
#pragma once

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

namespace mbgen {

class TemplateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Replaces every @NAME@ in `text` by values.at(NAME). Throws TemplateError if a
/// placeholder has no value or a value is never used; `where` names the template.
std::string fill_template(const std::string& text, const std::map<std::string, std::string>& values,
                          const std::string& where);

/// The templates/ folder: MBGEN_TEMPLATE_DIR if set, else data_dir()/templates
/// (support/resources.hpp).
std::filesystem::path default_template_dir();

std::string read_text_file(const std::filesystem::path& path);

}  // namespace mbgen
