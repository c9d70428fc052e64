/* test_methods.c - the registry: every row's facts agree with the kernels
 * and the error table; and the status messages. */
#include <string.h>
#include "error/error_bins.h"
#include "nrm/error_model.h"
#include "nrm/fixed_error_model.h"
#include "nrm/kernel.h"
#include "nrm/methods.h"
#include "nrm/simd.h"
#include "testing.h"

static void test_names_unique_and_parse_back(void **state)
{
    (void)state;
    size_t n = nrm_method_count();
    assert_true(n >= 18);
    assert_null(nrm_method_at(n));
    for (size_t i = 0; i < n; i++) {
        const nrm_method_info *a = nrm_method_at(i);
        assert_true(a->name && a->source && a->cost && a->error);
        nrm_method m;
        assert_int_equal(nrm_method_parse(a->name, &m), NRM_OK);
        assert_int_equal(nrm_method_index(m), (int)i);
        assert_string_equal(nrm_method_name(m), a->name);
        for (size_t j = i + 1; j < n; j++)
            assert_true(strcmp(a->name, nrm_method_at(j)->name) != 0);
    }
    nrm_method m;
    assert_int_equal(nrm_method_parse("nlerp", &m), NRM_OK);
    assert_true(m.span == NRM_SPAN_NLERP && m.norm == NRM_CLASSICAL);
    assert_int_equal(nrm_method_parse("phong-magic", &m), NRM_E_UNKNOWN);
    assert_int_equal(nrm_method_parse(NULL, &m), NRM_E_ARG);
}

/* Every registry row has exactly one error-table row under its name, and
 * every table row names a registered method. */
static void test_error_table_rows_match_the_registry(void **state)
{
    (void)state;
    for (size_t i = 0; i < nrm_method_count(); i++) {
        const nrm_method_info *a = nrm_method_at(i);
        size_t rows = 0;
        for (size_t r = 0; r < nrm_error_table_rows_; r++)
            rows += strcmp(nrm_error_table_[r].method, a->name) == 0;
        if (rows != 1)
            fail_msg("%s has %zu error-table rows", a->name, rows);
        nrm_span_error e;
        assert_int_equal(nrm_error_model(a->method, 0.5, 64, &e), NRM_OK);
    }
    for (size_t r = 0; r < nrm_error_table_rows_; r++) {
        nrm_method m;
        if (nrm_method_parse(nrm_error_table_[r].method, &m) != NRM_OK || strcmp(nrm_method_name(m), nrm_error_table_[r].method))
            fail_msg("error-table row '%s' is no registered method", nrm_error_table_[r].method);
    }
}

/* A row's formats are exactly those its kernels run in: nrm_span_any() is
 * refused with NRM_E_UNSUPPORTED in the others, and a fixed format has a
 * stated bound exactly when the row says it runs there. */
static void test_formats_match_the_kernels(void **state)
{
    (void)state;
    enum { M = 9 };
    float x[M], y[M], z[M];
    int32_t raw[3 * M];
    for (size_t i = 0; i < nrm_method_count(); i++) {
        const nrm_method_info *a = nrm_method_at(i);
        assert_true(a->formats & NRM_FORMAT_BIT(NRM_FORMAT_F32));
        assert_true((unsigned)a->model < NRM_MODEL_COUNT);
        assert_int_equal(nrm_method_model(a->method), a->model);
        for (int f = 0; f < NRM_FORMAT_COUNT; f++) {
            int says = (a->formats & NRM_FORMAT_BIT(f)) != 0;
            nrm_status st = nrm_span_any((nrm_kernel){a->method, (nrm_format)f}, nrm_v3(1, 0, 0), nrm_v3(0, 0.6f, 0.8f), M,
                                         x, y, z, raw);
            if (says != (st == NRM_OK) || (!says && st != NRM_E_UNSUPPORTED))
                fail_msg("%s in %s: the row says %d, the kernel gives %s", a->name, nrm_format_name((nrm_format)f), says,
                         nrm_strerror(st));
            assert_int_equal(nrm_format_supports((nrm_format)f, a->method), says);
            if (f != NRM_FORMAT_F32)
                assert_int_equal(nrm_fx_error_bound((nrm_format)f, a->method, 0.5, M) > 0, says);
        }
        assert_int_equal(a->fixed_bound != NULL, (a->formats & ~NRM_FORMAT_BIT(NRM_FORMAT_F32)) != 0);
    }
    assert_false(nrm_format_supports(NRM_FORMAT_COUNT, (nrm_method){NRM_SPAN_NLERP, NRM_CLASSICAL}));
    assert_false(nrm_format_supports(NRM_FORMAT_F32, (nrm_method){NRM_SPAN_KIND_COUNT, NRM_CLASSICAL}));
    assert_null(nrm_method_info_of((nrm_method){NRM_SPAN_NLERP, NRM_NORMALIZER_COUNT}));
}

static void test_strerror(void **state)
{
    (void)state;
    for (int s = NRM_OK; s <= NRM_E_RANGE; s++)
        for (int t = s + 1; t <= NRM_E_RANGE; t++)
            assert_true(strcmp(nrm_strerror((nrm_status)s), nrm_strerror((nrm_status)t)) != 0);
    assert_string_equal(nrm_strerror((nrm_status)1000), "unknown status");
}

/* The parsers refuse NULL as nrm_method_parse() does; a method whose norm is out of range runs nowhere. */
static void test_parsers_and_unused_norm(void **state)
{
    (void)state;
    nrm_format f = NRM_FORMAT_Q16_16;
    nrm_simd p = NRM_SIMD_AVX2;
    nrm_method m;
    assert_int_equal(nrm_format_parse(NULL, &f), NRM_E_ARG);
    assert_int_equal(nrm_format_parse("q2.13", NULL), NRM_E_ARG);
    assert_int_equal(nrm_simd_parse(NULL, &p), NRM_E_ARG);
    assert_int_equal(nrm_simd_parse("avx2", NULL), NRM_E_ARG);
    assert_int_equal(nrm_method_parse(NULL, &m), NRM_E_ARG);
    assert_int_equal(nrm_format_parse("Q2.13", &f), NRM_E_UNKNOWN);
    assert_int_equal(nrm_simd_parse("", &p), NRM_E_UNKNOWN);
    assert_true(f == NRM_FORMAT_Q16_16 && p == NRM_SIMD_AVX2); /* untouched */
    assert_int_equal(nrm_format_parse("q2.13", &f), NRM_OK);
    assert_int_equal(f, NRM_FORMAT_Q2_13);
    for (int s = 0; s < NRM_SPAN_KIND_COUNT; s++)
        for (int g = 0; g < NRM_FORMAT_COUNT; g++)
            assert_false(nrm_format_supports((nrm_format)g, (nrm_method){(nrm_span_kind)s, (nrm_normalizer)99}));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names_unique_and_parse_back),
        cmocka_unit_test(test_parsers_and_unused_norm),
        cmocka_unit_test(test_error_table_rows_match_the_registry),
        cmocka_unit_test(test_formats_match_the_kernels),
        cmocka_unit_test(test_strerror),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
