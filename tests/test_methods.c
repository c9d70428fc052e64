/* test_methods.c - the registry and the status messages. */
#include <string.h>
#include "nrm/methods.h"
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

static void test_strerror(void **state)
{
    (void)state;
    for (int s = NRM_OK; s <= NRM_E_RANGE; s++)
        for (int t = s + 1; t <= NRM_E_RANGE; t++)
            assert_true(strcmp(nrm_strerror((nrm_status)s), nrm_strerror((nrm_status)t)) != 0);
    assert_string_equal(nrm_strerror((nrm_status)1000), "unknown status");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names_unique_and_parse_back),
        cmocka_unit_test(test_strerror),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
