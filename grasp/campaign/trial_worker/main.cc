// graspsim_trial_worker CAMPAIGN_DIR ASSET_DIR PARENT_PID: runs the campaign trials graspsim run
// gives it on stdin, one after another (grasp/campaign/trial_worker.h).
#include "grasp/campaign/trial_worker.h"

int main(int argc, char** argv) { return graspsim::trialWorkerMain(argc, argv); }
