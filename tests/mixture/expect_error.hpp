// Test helper: runs a callable that must throw mixture::Error with the given
// status and a message containing the given text.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"

template <class Call>
void expect_error(Call&& call, mixture_status status, const std::string& message_part) {
  try {
    call();
    ADD_FAILURE() << "expected mixture::Error with status " << status;
  } catch (const mixture::Error& e) {
    EXPECT_EQ(e.status(), status) << e.what();
    EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos)
        << "message '" << e.what() << "' lacks '" << message_part << "'";
  }
}
