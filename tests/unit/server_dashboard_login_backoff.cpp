// Wrong tokens back off per client address; the stream caps count per identity and in all;
// tokens compare without an early exit.

#include <gtest/gtest.h>

#include "server/dashboard/login_backoff.h"
#include "server/dashboard/stream_quota.h"
#include "server/service/auth.h"

namespace hotbed::server {
namespace {

using namespace std::chrono_literals;

TEST(LoginBackoff, ShutsAnAddressOutForDoublingIntervalsAfterTheFreeFailures) {
  LoginBackoff backoff;
  const auto t0 = LoginBackoff::Clock::now();
  for (int n = 0; n < LoginBackoff::kFreeFailures; ++n) {
    EXPECT_EQ(backoff.failed("10.0.0.1", t0), 0s) << n;
    EXPECT_EQ(backoff.shut_out_for("10.0.0.1", t0), 0s);
  }
  EXPECT_EQ(backoff.failed("10.0.0.1", t0), 1s);
  EXPECT_EQ(backoff.shut_out_for("10.0.0.1", t0 + 400ms), 600ms);
  EXPECT_EQ(backoff.shut_out_for("10.0.0.2", t0), 0s);  // another address is free
  EXPECT_EQ(backoff.failed("10.0.0.1", t0 + 1s), 2s);
  EXPECT_EQ(backoff.failed("10.0.0.1", t0 + 3s), 4s);
  for (int n = 0; n < 20; ++n) backoff.failed("10.0.0.1", t0 + 10s);
  EXPECT_EQ(backoff.shut_out_for("10.0.0.1", t0 + 10s), LoginBackoff::kLongestWait);

  // An hour without a wrong token forgets them; a right token meanwhile does not.
  const auto later = t0 + 10s + LoginBackoff::kForgetAfter;
  EXPECT_EQ(backoff.shut_out_for("10.0.0.1", later), 0s);
  EXPECT_EQ(backoff.failed("10.0.0.1", later), 0s);
}

TEST(LoginBackoff, RetryAfterRoundsUp) {
  EXPECT_EQ(retry_after_seconds(1ms), 1);
  EXPECT_EQ(retry_after_seconds(1s), 1);
  EXPECT_EQ(retry_after_seconds(1001ms), 2);
}

TEST(StreamQuota, CapsEachIdentityAndTheWhole) {
  StreamQuota quota(5, 3);
  using A = StreamQuota::Admission;
  for (int n = 0; n < 3; ++n) EXPECT_EQ(quota.acquire("alice"), A::kAdmitted);
  EXPECT_EQ(quota.acquire("alice"), A::kIdentityFull);
  EXPECT_EQ(quota.acquire("bob"), A::kAdmitted);
  EXPECT_EQ(quota.acquire("bob"), A::kAdmitted);
  EXPECT_EQ(quota.acquire("carol"), A::kServerFull);
  EXPECT_EQ(quota.open(), 5);
  quota.release("alice");
  EXPECT_EQ(quota.open("alice"), 2);
  EXPECT_EQ(quota.acquire("carol"), A::kAdmitted);
  quota.release("dave");  // never admitted: nothing to give back
  EXPECT_EQ(quota.open(), 5);
}

TEST(Authenticator, ComparesTokensWhole) {
  EXPECT_TRUE(constant_time_equal("abc", "abc"));
  EXPECT_FALSE(constant_time_equal("abc", "abd"));
  EXPECT_FALSE(constant_time_equal("abc", "ab"));
  auto auth = Authenticator::from_text("secret-1 alice\nsecret-2 bob read-only\n", "tokens");
  ASSERT_TRUE(auth.ok());
  EXPECT_EQ(auth->identify("Bearer secret-2"), "bob");
  EXPECT_EQ(auth->identify("Bearer secret-"), std::nullopt);  // a prefix is not the token
  EXPECT_EQ(auth->identify("Bearer secret-12"), std::nullopt);
  EXPECT_FALSE(auth->may_write("Bearer secret-2"));
  EXPECT_TRUE(auth->may_write("Bearer secret-1"));
}

}  // namespace
}  // namespace hotbed::server
