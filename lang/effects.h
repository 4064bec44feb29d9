#pragma once
// Effects are delegated to the host: lang never writes files or prints. The interpreter runs the
// effect statements in source order, and only after every value they need has evaluated without
// error (a run is all or nothing). The host resolves paths (relative to the script's folder for
// inputs, to its output folder for outputs) and decides the formats.

#include <string>
#include <vector>

#include "lang/report.h"
#include "lang/source.h"
#include "lang/value.h"

namespace fishbone::lang {

struct EffectContext {
  std::string script_folder;  // the folder of the script being run
  SourceRange range;          // the effect statement
};

class EffectHost {
 public:
  virtual ~EffectHost() = default;
  // `save VALUE to PATH`: a mesh by extension (.obj .off .ply .stl), a record or metrics to .json.
  virtual void save(const Value& value, const std::string& path, const EffectContext& context) = 0;
  // `render VALUE to PATH`.
  virtual void render(const Value& value, const std::string& path,
                      const EffectContext& context) = 0;
  // `report A, B, ...` (format_report makes the usual table).
  virtual void report(const std::vector<ReportItem>& items, const EffectContext& context) = 0;
  // After the effects of a run: commit() when every one succeeded, rollback() when one threw
  // (a host that stages files renames them into place on commit only).
  virtual void commit() {}
  virtual void rollback() {}
};

// A host that ignores every effect (for evaluating without output).
class NullEffectHost : public EffectHost {
 public:
  void save(const Value&, const std::string&, const EffectContext&) override {}
  void render(const Value&, const std::string&, const EffectContext&) override {}
  void report(const std::vector<ReportItem>&, const EffectContext&) override {}
};

}  // namespace fishbone::lang
