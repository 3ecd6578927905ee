// Status codes and versions of the libmixture C API skeleton.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "mixture/mixture.h"

TEST(MixtureCapiStatus, ValuesArePinnedAndStringsDistinct) {
  EXPECT_EQ(MIXTURE_SUCCESS, 0);
  EXPECT_EQ(MIXTURE_ERROR_INVALID_PARAMETER, 4);
  EXPECT_EQ(MIXTURE_ERROR_INTERNAL, 7);
  std::set<std::string> texts;
#define MIXTURE_COLLECT_(name, value, text) texts.insert(mixture_status_string(name));
  MIXTURE_STATUS_LIST(MIXTURE_COLLECT_)
#undef MIXTURE_COLLECT_
  EXPECT_EQ(texts.size(), 8u);
  EXPECT_STREQ(mixture_status_string(static_cast<mixture_status>(-3)), "unknown status code");
}

TEST(MixtureCapiStatus, RuntimeVersionMatchesHeader) {
  EXPECT_EQ(mixture_version_number(), static_cast<uint32_t>(MIXTURE_VERSION_NUMBER));
  EXPECT_STREQ(mixture_version_string(), MIXTURE_VERSION_STRING);
}
