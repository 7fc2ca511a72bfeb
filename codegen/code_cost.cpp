// Custom-code cost on glslang's AST: every array symbol the code uses or declares globally.
#include "codegen/code_cost.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <set>

#include "shaders/embedded.h"

namespace codegen {

namespace {

// Scalars in a value of `type`, arrays and structs included; saturates rather than overflows.
long long scalarCount(const glslang::TType& type) {
    long long count = 0;
    if (type.isStruct()) {
        for (const glslang::TTypeLoc& member : *type.getStruct()) count += scalarCount(*member.type);
    } else if (type.isMatrix()) {
        count = type.getMatrixCols() * type.getMatrixRows();
    } else {
        count = std::max(1, type.getVectorSize());
    }
    if (const glslang::TArraySizes* sizes = type.getArraySizes()) {
        for (int d = 0; d < sizes->getNumDims(); ++d) {
            const long long size = std::max(1, sizes->getDimSize(d));
            count = count > (1LL << 40) / size ? (1LL << 40) : count * size;
        }
    }
    return count;
}

bool holdsArray(const glslang::TType& type) {
    if (type.isArray()) return true;
    if (!type.isStruct()) return false;
    for (const glslang::TTypeLoc& member : *type.getStruct())
        if (holdsArray(*member.type)) return true;
    return false;
}

// Each distinct array-holding symbol once, where it first appears.
class ArrayFinder : public glslang::TIntermTraverser {
public:
    struct Found {
        std::string name;
        long long values = 0;
        int line = 0;
    };
    void visitSymbol(glslang::TIntermSymbol* symbol) override {
        const glslang::TType& type = symbol->getType();
        if (!holdsArray(type) || !m_seen.insert(symbol->getId()).second) return;
        found.push_back({symbol->getName().c_str(), scalarCount(type), symbol->getLoc().line});
    }
    std::vector<Found> found;

private:
    std::set<long long> m_seen;
};

std::string prelude() {
    std::string text = "#version 400 core\n";
    for (const char* lib : {"lib/scene.glsl", "lib/fragment/context.glsl"})
        if (auto t = shaders::findEmbedded(lib)) text += std::string(*t) + "\n";
    return text;
}

// A problem in the code, before it is put on a node: the code's line (0: the code as a whole).
struct Finding {
    int line = 0;
    std::string text;
};

std::vector<Finding> measure(const std::string& code) {
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });
    static const std::string before = prelude();
    const int firstLine = static_cast<int>(std::count(before.begin(), before.end(), '\n')) + 1;
    const std::string source = before + code + "\nvoid main() {}\n";
    glslang::TShader shader(EShLangFragment);
    const char* text = source.c_str();
    shader.setStrings(&text, 1);
    shader.setEnvInput(glslang::EShSourceGlsl, EShLangFragment, glslang::EShClientNone, 100);
    if (!shader.parse(GetDefaultResources(), 400, false, EShMsgDefault)) return {};
    ArrayFinder finder;
    shader.getIntermediate()->getTreeRoot()->traverse(&finder);

    const std::string limit = " over the limit of " + std::to_string(kMaxCustomArrayValues) +
                              " for a custom node (the driver's compile grows with array sizes)";
    std::vector<Finding> out;
    long long total = 0;
    for (const ArrayFinder::Found& f : finder.found) {
        if (f.line < firstLine) continue;  // the prelude's own
        total += f.values;
        if (f.values > kMaxCustomArrayValues)
            out.push_back({f.line - firstLine + 1,
                           "array \"" + f.name + "\" holds " + std::to_string(f.values) + " values," + limit});
    }
    if (out.empty() && total > kMaxCustomArrayValues)
        out.push_back({0, "its arrays hold " + std::to_string(total) + " values together," + limit});
    return out;
}

}  // namespace

std::vector<graph::Diagnostic> checkCustomCodeCost(const std::string& nodeId, const std::string& type,
                                                   const std::string& code) {
    static std::mutex mutex;
    static std::map<std::string, std::vector<Finding>> verdicts;  // by code
    std::vector<Finding> findings;
    bool known = false;
    {
        std::lock_guard<std::mutex> lock(mutex);
        auto it = verdicts.find(code);
        if ((known = it != verdicts.end())) findings = it->second;
    }
    if (!known) {
        findings = measure(code);
        std::lock_guard<std::mutex> lock(mutex);
        if (verdicts.size() > 256) verdicts.clear();  // each edit of custom code is a new entry
        verdicts.emplace(code, findings);
    }
    std::vector<graph::Diagnostic> out;
    for (const Finding& f : findings) {
        graph::Diagnostic d;
        d.node = nodeId;
        d.field = "code";
        d.line = f.line;
        d.message = "node \"" + nodeId + "\" (" + type +
                    "): " + (f.line ? "code line " + std::to_string(f.line) + ": " : "") + f.text;
        out.push_back(std::move(d));
    }
    return out;
}

}  // namespace codegen
