// Tests of the settings cache (settings_cache.hpp): one parse per distinct text, the digest of
// what was read, and refusals of garbled or foreign settings.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "lamarck_core/settings_cache.hpp"

using lamarck::SettingsCache;

namespace {

std::string settingsWithTimestep(double timestep) {
  lamarck::Config config;
  config.physics.timestep = timestep;
  return lamarck::simulationSettingsYaml(config);
}

}  // namespace

TEST(SettingsCache, TheSameTextGivesTheSameParsedConfiguration) {
  SettingsCache cache;
  const std::string text = settingsWithTimestep(0.001);
  const SettingsCache::Entry a = cache.get(text, "");
  const SettingsCache::Entry b = cache.get(text, lamarck::settingsDigest(text));
  EXPECT_EQ(a.config, b.config);  // parsed once: the same object
  EXPECT_EQ(a.config->physics.timestep, 0.001);
  EXPECT_EQ(a.digest, lamarck::settingsDigest(text));
  const SettingsCache::Entry other = cache.get(settingsWithTimestep(0.002), "");
  EXPECT_NE(other.config, a.config);
  EXPECT_EQ(other.config->physics.timestep, 0.002);
  EXPECT_NE(other.digest, a.digest);
}

TEST(SettingsCache, TheDigestIsThatOfTheSettingsAsRead) {
  // Settings with a section left out read as its defaults: the digest states what runs.
  SettingsCache cache;
  const std::string partial = "physics: {timestep: 0.001}\n";
  const SettingsCache::Entry entry = cache.get(partial, "");
  EXPECT_EQ(entry.digest, lamarck::settingsDigest(lamarck::simulationSettingsYaml(*entry.config)));
  EXPECT_EQ(entry.digest, lamarck::settingsDigest(settingsWithTimestep(0.001)));
  EXPECT_NE(entry.digest, lamarck::settingsDigest(partial));
}

TEST(SettingsCache, RefusesAGarbledDigestAndSettingsThatDoNotParse) {
  SettingsCache cache;
  const std::string text = settingsWithTimestep(0.001);
  EXPECT_THROW(cache.get(text, "0123456789abcdef"), std::runtime_error);
  EXPECT_THROW(cache.get("physics: {timestep: fast}\n", ""), std::runtime_error);
  EXPECT_THROW(cache.get("evolution: {population: 3}\n", ""), std::runtime_error);  // not a simulation section
  EXPECT_THROW(cache.get("[1, 2", ""), std::runtime_error);
  // A refusal leaves the cache as it was.
  EXPECT_EQ(cache.get(text, "").config->physics.timestep, 0.001);
}

TEST(SettingsCache, ManyDistinctSettingsStillEachReadRight) {
  SettingsCache cache;
  for (int k = 1; k <= 40; ++k) {        // more than the cache keeps
    const double timestep = 0.0004 / k;  // each a whole fraction of the 25 Hz motion period
    EXPECT_EQ(cache.get(settingsWithTimestep(timestep), "").config->physics.timestep, timestep) << k;
  }
  EXPECT_EQ(cache.get(settingsWithTimestep(0.0004), "").config->physics.timestep, 0.0004);
}
