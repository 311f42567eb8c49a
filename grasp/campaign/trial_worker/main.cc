// graspsim_trial_worker CAMPAIGN_DIR TRIAL_ID ASSET_DIR PARENT_PID ATTEMPT FRAMES: one campaign
// trial in a process of its own, started by graspsim run (grasp/campaign/trial_worker.h).
#include "grasp/campaign/trial_worker.h"

int main(int argc, char** argv) { return graspsim::trialWorkerMain(argc, argv); }
