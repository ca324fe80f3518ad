// A library of the kind a user writes and names in controlDict's `libs` (core/Libraries.hpp): it
// adds a function object `stepCounter` that writes the number of steps it has seen, for
// tests/apps/CaseLibrariesTest.cpp.
#include "postProcessing/FunctionObject.hpp"

namespace {

class StepCounter : public dfdrl::FunctionObject {
public:
    StepCounter(const std::string& name, const dfdrl::FunctionObjectContext& ctx)
        : FunctionObject(name),
          file_(ctx.outputDir / "steps.dat", {"# steps seen by stepCounter"}, {"steps"}) {}
    void execute(const dfdrl::FlowView& flow) override {
        file_.writeRow(flow.time, {static_cast<double>(++steps_)});
    }

private:
    dfdrl::DatFile file_;
    long steps_ = 0;
};

} // namespace

extern "C" void dfdrlRegisterLibrary() {
    dfdrl::functionObjects().add("stepCounter", [](const std::string& name, const dfdrl::Dictionary& d,
                                                   const dfdrl::FunctionObjectContext& ctx) {
        d.checkAllRead(); // a key it does not know is an error, as for the built-in ones
        return std::make_unique<StepCounter>(name, ctx);
    });
}
