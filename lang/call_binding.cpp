#include "lang/call_binding.h"

#include <algorithm>

#include <fmt/format.h>

#include "lang/suggest.h"

namespace fishbone::lang {
namespace {

class Binder {
 public:
  Binder(std::string_view callee, const std::vector<SignatureParameter>& parameters,
         const std::vector<CallArgument>& arguments)
      : callee_(callee), parameters_(parameters), arguments_(arguments) {
    result_.arguments.resize(parameters.size());
  }

  CallBinding bind(const SourceRange& callee_range) {
    bool named_seen = false;
    std::size_t next_positional = 0;
    for (std::size_t i = 0; i < arguments_.size(); ++i) {
      if (arguments_[i].name) {
        named_seen = true;
        bind_named(i);
      } else if (named_seen) {
        problem(arguments_[i].value_range, "a positional argument cannot follow a named argument");
      } else {
        bind_positional(i, next_positional);
      }
    }
    for (std::size_t p = 0; p < parameters_.size(); ++p) {
      if (parameters_[p].required && result_.arguments[p].empty()) {
        problem(callee_range, fmt::format("missing argument '{}' in the call to '{}'",
                                          parameters_[p].name, callee_));
      }
    }
    return std::move(result_);
  }

 private:
  void problem(const SourceRange& range, std::string message) {
    result_.problems.push_back({range, std::move(message)});
  }

  void bind_positional(std::size_t argument, std::size_t& next) {
    while (next < parameters_.size() && !parameters_[next].rest && !result_.arguments[next].empty())
      ++next;
    if (next >= parameters_.size()) {
      problem(arguments_[argument].value_range,
              fmt::format("too many arguments to '{}': it takes {}", callee_, capacity()));
      return;
    }
    result_.arguments[next].push_back(argument);
    if (!parameters_[next].rest) ++next;
  }

  void bind_named(std::size_t argument) {
    const std::string& name = *arguments_[argument].name;
    const auto found = std::find_if(parameters_.begin(), parameters_.end(),
                                    [&](const SignatureParameter& p) { return p.name == name; });
    if (found == parameters_.end()) {
      std::vector<std::string> names;
      for (const auto& parameter : parameters_) names.push_back(parameter.name);
      problem(arguments_[argument].name_range,
              fmt::format("'{}' has no parameter named '{}'{}", callee_, name,
                          did_you_mean(name, names)));
      return;
    }
    const auto index = static_cast<std::size_t>(found - parameters_.begin());
    if (found->rest) {
      problem(arguments_[argument].name_range,
              fmt::format("'{}' collects the positional arguments of '{}' and cannot be named",
                          name, callee_));
    } else if (!result_.arguments[index].empty()) {
      problem(arguments_[argument].name_range, fmt::format("argument '{}' is given twice", name));
    } else {
      result_.arguments[index].push_back(argument);
    }
  }

  std::string capacity() const {
    const std::size_t count = parameters_.size();
    return count == 1 ? "1 argument" : fmt::format("{} arguments", count);
  }

  std::string_view callee_;
  const std::vector<SignatureParameter>& parameters_;
  const std::vector<CallArgument>& arguments_;
  CallBinding result_;
};

}  // namespace

CallBinding bind_call(std::string_view callee, const std::vector<SignatureParameter>& parameters,
                      const std::vector<CallArgument>& arguments, const SourceRange& callee_range) {
  return Binder(callee, parameters, arguments).bind(callee_range);
}

}  // namespace fishbone::lang
