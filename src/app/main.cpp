// Program entry point; everything lives in app::runApp so tests can link the same code.
#include "app/app.h"

int main(int argc, char** argv) {
  return terranaut::app::runApp(argc, argv);
}
