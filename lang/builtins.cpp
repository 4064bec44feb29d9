#include "lang/builtins.h"

#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace fishbone::lang {
namespace {

std::string join_names(std::initializer_list<std::string_view> names) {
  std::string text;
  std::size_t i = 0;
  for (const auto name : names) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += name;
    ++i;
  }
  return text;
}

void validate(const Builtin& builtin) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < builtin.parameters.size(); ++i) {
    const ParameterSpec& parameter = builtin.parameters[i];
    if (!seen.insert(parameter.name).second) {
      throw std::invalid_argument(
          fmt::format("builtin '{}': parameter '{}' appears twice", builtin.name, parameter.name));
    }
    if (parameter.presence == Presence::rest && i + 1 != builtin.parameters.size()) {
      throw std::invalid_argument(fmt::format("builtin '{}': rest parameter '{}' must be last",
                                              builtin.name, parameter.name));
    }
    if (parameter.presence == Presence::defaulted &&
        (!parameter.default_value || !parameter.type.accepts(*parameter.default_value))) {
      throw std::invalid_argument(fmt::format("builtin '{}': the default of '{}' is not {}",
                                              builtin.name, parameter.name,
                                              parameter.type.describe()));
    }
  }
  if (!builtin.function) {
    throw std::invalid_argument(fmt::format("builtin '{}' has no function", builtin.name));
  }
}

}  // namespace

ParameterSpec required_param(std::string name, Type type, std::string doc) {
  return ParameterSpec{std::move(name), std::move(type), Presence::required, std::nullopt,
                       std::move(doc)};
}

ParameterSpec default_param(std::string name, Type type, Value default_value, std::string doc) {
  return ParameterSpec{std::move(name), std::move(type), Presence::defaulted,
                       std::move(default_value), std::move(doc)};
}

ParameterSpec optional_param(std::string name, Type type, std::string doc) {
  return ParameterSpec{std::move(name), std::move(type), Presence::optional, std::nullopt,
                       std::move(doc)};
}

ParameterSpec rest_param(std::string name, Type element_type, std::string doc) {
  return ParameterSpec{std::move(name), std::move(element_type), Presence::rest, std::nullopt,
                       std::move(doc)};
}

Arguments::Arguments(const Builtin& builtin, std::vector<Entry> entries, SourceRange call_range)
    : builtin_(&builtin), entries_(std::move(entries)), call_range_(std::move(call_range)) {}

const Arguments::Entry& Arguments::entry(std::string_view name) const {
  for (const Entry& entry : entries_) {
    if (entry.spec->name == name) return entry;
  }
  throw BuiltinError(
      fmt::format("internal error: '{}' has no parameter '{}'", builtin_->name, name));
}

bool Arguments::has(std::string_view name) const {
  return entry(name).value.has_value();
}

bool Arguments::given(std::string_view name) const {
  return entry(name).given;
}

const Value& Arguments::get(std::string_view name) const {
  const Entry& found = entry(name);
  if (!found.value) throw BuiltinError(fmt::format("missing argument '{}'", name));
  return *found.value;
}

double Arguments::number(std::string_view name) const {
  return get(name).as_number();
}

std::int64_t Arguments::integer(std::string_view name) const {
  const double value = number(name);
  if (!std::isfinite(value) || value != std::floor(value) || std::fabs(value) > 9.0e15) {
    fail(name, fmt::format("'{}' must be a whole number, not {}", name, format_number(value)));
  }
  return static_cast<std::int64_t>(value);
}

bool Arguments::boolean(std::string_view name) const {
  return get(name).as_bool();
}

const std::string& Arguments::string(std::string_view name) const {
  return get(name).as_string();
}

const Vector& Arguments::vector(std::string_view name) const {
  return get(name).as_vector();
}

const List& Arguments::list(std::string_view name) const {
  return get(name).as_list();
}

const Record& Arguments::record(std::string_view name) const {
  return get(name).as_record();
}

const SourceRange& Arguments::range(std::string_view name) const {
  return entry(name).range;
}

void Arguments::fail(std::string_view name, const std::string& message) const {
  throw BuiltinError(std::string(name), message);
}

std::string_view Arguments::exactly_one_of(std::initializer_list<std::string_view> names) const {
  const auto present = at_most_one_of(names);
  if (!present) {
    throw BuiltinError(fmt::format("'{}' needs one of {}", builtin_->name, join_names(names)));
  }
  return *present;
}

std::optional<std::string_view> Arguments::at_most_one_of(
    std::initializer_list<std::string_view> names) const {
  std::optional<std::string_view> present;
  for (const auto name : names) {
    if (!has(name)) continue;
    if (present) {
      fail(name,
           fmt::format("give only one of {} ('{}' is already given)", join_names(names), *present));
    }
    present = name;
  }
  return present;
}

double CallContext::call_number(const Value& function, std::vector<Value> arguments) {
  const Value result = call(function, std::move(arguments));
  if (!result.is_number()) {
    throw BuiltinError(
        fmt::format("the function must return a number, not {}", with_article(type_name(result))));
  }
  return result.as_number();
}

BuiltinModule& BuiltinModule::add(Builtin builtin) {
  validate(builtin);
  builtins_.push_back(std::move(builtin));
  return *this;
}

BuiltinModule& BuiltinModule::add_constant(Constant constant) {
  constants_.push_back(std::move(constant));
  return *this;
}

void BuiltinTable::add_module(const BuiltinModule& module) {
  auto insert = [&](const std::string& name, Entry entry) {
    if (entries_.count(name) > 0) {
      throw std::invalid_argument(
          fmt::format("builtin '{}' of module '{}' is already defined by module '{}'", name,
                      module.name(), entries_.at(name).module));
    }
    entries_.emplace(name, std::move(entry));
  };
  for (const Builtin& builtin : module.builtins()) {
    insert(builtin.name, Entry{std::make_shared<const Builtin>(builtin), nullptr, module.name()});
  }
  for (const Constant& constant : module.constants()) {
    insert(constant.name,
           Entry{nullptr, std::make_shared<const Constant>(constant), module.name()});
  }
}

const Builtin* BuiltinTable::find_function(std::string_view name) const {
  const auto found = entries_.find(name);
  return found == entries_.end() ? nullptr : found->second.function.get();
}

const Constant* BuiltinTable::find_constant(std::string_view name) const {
  const auto found = entries_.find(name);
  return found == entries_.end() ? nullptr : found->second.constant.get();
}

std::string BuiltinTable::module_of(std::string_view name) const {
  const auto found = entries_.find(name);
  return found == entries_.end() ? std::string() : found->second.module;
}

std::vector<std::string> BuiltinTable::names() const {
  std::vector<std::string> names;
  for (const auto& [name, entry] : entries_) names.push_back(name);
  return names;
}

}  // namespace fishbone::lang
