// Exceptions of the verbs -> message and exit code, in one place.
#include "cli.hpp"

#include "csv.hpp"
#include "model_io.hpp"
#include "number.hpp"
#include "resources.hpp"

#include <iostream>

namespace mbgen::cli {

int report_errors(const std::function<int()>& run) {
  try {
    return run();
  } catch (const ModelError& e) {
    std::cerr << "mbgen: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const DataError& e) {
    std::cerr << "mbgen: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::cerr << "mbgen: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const NumberError& e) {
    std::cerr << "mbgen: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "mbgen: error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace mbgen::cli
