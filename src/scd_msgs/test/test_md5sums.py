"""The definitions moved here from spatial_change_detection and region_definition_tool unchanged:
ROS 1 matches peers and bag readers by MD5 sum, so a changed sum would cut off nodes and bags of
the old package names."""
from scd_msgs.msg import Inconsistency, InconsistencyArray
from scd_msgs.srv import FilePath

# rosmsg/rossrv md5 of spatial_change_detection/Inconsistency(Array) and
# region_definition_tool/FilePath before the move.
EXPECTED = {
    Inconsistency: "03a2a60d65de5ace068a9c1d35418cd4",
    InconsistencyArray: "51e8a94561f481ed05490d653c066456",
    FilePath: "a6bc470520bc753be0bc358804c232a4",
}


def test_md5_sums_are_those_of_the_old_packages():
    assert {cls.__name__: cls._md5sum for cls in EXPECTED} == {
        cls.__name__: md5 for cls, md5 in EXPECTED.items()}


def test_types_carry_the_new_package_name():
    assert Inconsistency._type == "scd_msgs/Inconsistency"
    assert InconsistencyArray._type == "scd_msgs/InconsistencyArray"
    assert FilePath._type == "scd_msgs/FilePath"
