// input_error.h: check that a call throws rheo::InputError whose message names what it should.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "core/error.h"

namespace rheo::test {

// Runs f(); expects an InputError whose message contains every fragment (key, value, range...).
template <class F>
void expect_input_error(F f, std::initializer_list<const char*> fragments) {
    try {
        f();
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        for (const char* frag : fragments)
            EXPECT_NE(std::string(e.what()).find(frag), std::string::npos)
                << "'" << frag << "' not in: " << e.what();
    }
}

}  // namespace rheo::test
