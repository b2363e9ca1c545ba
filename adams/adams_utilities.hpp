#pragma once
// The Adams utility subroutines the FIESUB library calls (C interface, slv_c_utils.h of the
// Adams SDK), found in the process the library runs in: each entry is null where the
// library runs outside Adams (a harness may provide its own: bushing_fiesub_set_host, or
// export c_gtaray from its executable as the solver does).
namespace bushing::adams {

struct AdamsUtilities {
    void (*errmes)(int errflg, const char* mesage, int id, const char* endflg);
    void (*usrmes)(int msgflg, const char* mesage, int id, const char* msgtyp);
    void (*serializeIntegers)(const int* data, int count);
    void (*unserializeIntegers)(int* data, int count);
    void (*serializeDoubles)(const double* data, int count);
    void (*unserializeDoubles)(double* data, int count);
    // c_gtaray(id, array, number, istat): ARRAY/id's NUMBERS (array_parlist.hpp)
    void (*gtaray)(int id, double* array, int* number, int* istat);
    // c_akispl(xval, zval, id, iord, array, errflg): SPLINE/id's Akima interpolant at xval
    // (zval 0 for a curve); array[0] the value (iord 0) or dy/dx (iord 1); errflg != 0 on an
    // error (a table curve's SPLINE, par_list.hpp layout 2)
    void (*akispl)(double xval, double zval, int id, int iord, double* array, int* errflg);
};

// ELF (Linux): weak references, bound by the dynamic loader to the solver's exports when
// the library is loaded. PE (Windows) has no weak imports: the names (c_errmes, c_usrmes,
// c_adams_serialize_integers, ..., c_gtaray, c_akispl) are looked up once, at the first call, in
// the export tables of every module of the process (the solver's executable and its DLLs), so the
// DLL loads without the Adams import libraries and binds to whichever module exports them.
// Thread-safe (a function-local static).
const AdamsUtilities& adamsUtilities();

}  // namespace bushing::adams
