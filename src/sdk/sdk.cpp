// libamosclimb_sdk.so: what a plug-in may ask the SDK at run time (its abi, the joint names).
#include "amosclimb/sdk/controller.h"

extern "C" {

uint32_t amosclimb_sdk_abi_version(void) {
  return AMOSCLIMB_SDK_ABI_VERSION;
}

const char* amosclimb_sdk_joint_name(int joint) {
  static const char* const names[AMOSCLIMB_SDK_JOINTS] = {
      "R1_TC", "R1_CTr", "R1_FTi", "R2_TC", "R2_CTr", "R2_FTi", "R3_TC", "R3_CTr", "R3_FTi", "L1_TC",
      "L1_CTr", "L1_FTi", "L2_TC", "L2_CTr", "L2_FTi", "L3_TC", "L3_CTr", "L3_FTi", "BJ"};
  return joint >= 0 && joint < AMOSCLIMB_SDK_JOINTS ? names[joint] : nullptr;
}
}
