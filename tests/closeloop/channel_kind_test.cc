// The sensor channels' names of the measured-run format, one predicate for every user.
#include "closeloop/channel_table.h"

#include <gtest/gtest.h>

// ------------------------------------------------------------------------- the channel kinds
// One predicate for the thermocouple and displacement channels (the reader, synth --sensors,
// the measurement chain's noise, the residuals): temp_<name>_C and disp_<name>_um.
TEST(ChannelKind, SensorChannelsAreTempNameCAndDispNameUm) {
  using closeloop::is_displacement_channel;
  using closeloop::is_temperature_channel;
  EXPECT_TRUE(is_temperature_channel("temp_inner_C"));
  EXPECT_TRUE(is_temperature_channel("temp_x_C"));
  EXPECT_FALSE(is_temperature_channel("temp_inner"));
  EXPECT_FALSE(is_temperature_channel("temp_C")); // no name
  EXPECT_FALSE(is_temperature_channel("disp_inner_1_um"));
  EXPECT_TRUE(is_displacement_channel("disp_inner_1_um"));
  EXPECT_FALSE(is_displacement_channel("disp_um"));
  EXPECT_FALSE(is_displacement_channel("disp_inner_1_mm"));
  EXPECT_FALSE(is_displacement_channel("speed_rpm"));
}
