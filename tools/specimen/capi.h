/* C API of the specimen generator (for ctypes/cffi from Python): one call runs a generation
   with the dem_specimen command-line options and writes its files. */
#ifndef DEM_SPECIMEN_CAPI_H
#define DEM_SPECIMEN_CAPI_H

#ifdef __cplusplus
extern "C" {
#endif

/* argv[0 .. argc-1] are the options, without a program name. Prints the summary on stdout
   unless "--quiet" is given. Returns 0 on success, 2 for bad arguments, 1 for other failures. */
int dem_specimen_run(int argc, const char* const* argv);

/* Same, with the options in one string split at white space (no quoting). */
int dem_specimen_run_line(const char* args);

/* Message of the last failed call in this thread ("" after a success). */
const char* dem_specimen_last_error(void);

#ifdef __cplusplus
}
#endif

#endif
