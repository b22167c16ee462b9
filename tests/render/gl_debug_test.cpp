// GL errors made visible: the KHR_debug recorder names the pass an error happened in, and an
// allocation the GL cannot make becomes an error naming what was being allocated.
#include <epoxy/gl.h>

#include <gtest/gtest.h>

#include "gl/debug.hpp"
#include "gl/objects.hpp"
#include "render_fixture.hpp"
#include "speculum/error.hpp"

namespace speculum {
namespace {

TEST(GlDebug, AnErrorIsReportedInsideItsPass) {
    // One callback per context: the shared renderer's recorder is handed back afterwards.
    test::sharedRenderer().setGlDebug(false);
    {
        gl::DebugOutput debug;
        debug.setEnabled(true);
        debug.pushGroup("outer");
        debug.pushGroup("broken_pass");
        glEnable(0x7fff);  // not a capability: GL_INVALID_ENUM
        debug.popGroup();
        glEnable(GL_DEPTH_TEST);  // no error
        debug.popGroup();
        const std::vector<std::string> errors = debug.takeErrors();
        ASSERT_EQ(errors.size(), 1u);
        EXPECT_NE(errors[0].find("in outer/broken_pass: "), std::string::npos) << errors[0];
        EXPECT_TRUE(debug.takeErrors().empty());
        glDisable(GL_DEPTH_TEST);
    }
    while (glGetError() != GL_NO_ERROR) {}
    test::sharedRenderer().setGlDebug(true);
}

TEST(GlDebug, APassThatLeavesStateChangedIsReported) {
    test::sharedRenderer().setGlDebug(false);
    {
        gl::DebugOutput debug;
        debug.setEnabled(true);
        debug.pushGroup("tidy_pass");
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // put back: nothing to report
        debug.popGroup();
        EXPECT_TRUE(debug.takeErrors().empty());
        debug.pushGroup("untidy_pass");
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        debug.popGroup();
        const std::vector<std::string> errors = debug.takeErrors();
        ASSERT_EQ(errors.size(), 1u);
        EXPECT_NE(errors[0].find("in untidy_pass: the pass left GL_UNPACK_ALIGNMENT changed (4 before, 1 after)"),
                  std::string::npos)
            << errors[0];
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }
    test::sharedRenderer().setGlDebug(true);
}

TEST(GlDebug, OutOfMemoryNamesTheAllocation) {
    // The error is made on purpose: the shared renderer's recorder must not see it.
    test::sharedRenderer().setGlDebug(false);
    gl::Buffer buffer = gl::Buffer::create();
    // A terabyte: more than any machine that runs these tests has.
    glNamedBufferStorage(buffer.id(), GLsizeiptr(1) << 40, nullptr, 0);
    try {
        gl::checkAllocation("test buffer of 1 TiB");
        FAIL() << "allocation of 1 TiB succeeded";
    } catch (const Error& e) {
        EXPECT_EQ(e.key(), "test buffer of 1 TiB");
        EXPECT_NE(e.reason().find("GL_OUT_OF_MEMORY"), std::string::npos) << e.what();
    }
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    test::sharedRenderer().setGlDebug(true);
}

}  // namespace
}  // namespace speculum
