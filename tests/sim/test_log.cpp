// log.csv columns (exactly as the issue lists them) and the events' JSON lines.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "steady/sim/log.hpp"

namespace steady::sim {
namespace {

TEST(Log, HeaderColumns) {
  std::string expected = "time";
  for (const char* d : {"x", "y", "z", "rx", "ry", "rz"}) {
    for (const char* c : {"sigma_", "cmd_p_", "cmd_v_", "cmd_a_", "meas_p_", "meas_v_"}) {
      expected += std::string(",") + c + d;
    }
  }
  expected += ",q_1,q_2,q_3,q_4,q_5,q_6,tau_1,tau_2,tau_3,tau_4,tau_5,tau_6";
  expected += ",ft_fx,ft_fy,ft_fz,ft_tx,ft_ty,ft_tz,range,img_u,img_v,img_size";
  expected += ",jt_1,jt_2,jt_3,jt_4,jt_5,jt_6";
  EXPECT_EQ(csv_header(), expected);
}

TEST(Log, RowsNameTheSubmoduleAndRoundTripNumbers) {
  CycleRecord r;
  r.time = 0.1;
  r.sigma = {0, 1, 2, 2, 2, 2};
  r.cmd_p[0] = 1.0 / 3.0;
  std::ostringstream out;
  write_csv(out, {r}, {"velocity_otg", "position_otg", "force_control"});
  std::istringstream in(out.str());
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(row.rfind("0.1,velocity_otg,0.3333333333333333,", 0), 0u) << row;
  EXPECT_NE(row.find(",position_otg,"), std::string::npos);
  EXPECT_EQ(std::stod(format_number(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(Log, EventLine) {
  SimEvent e;
  e.time = 1.25;
  e.cycle = 1250;
  e.kind = "detection";
  e.detector = "acceleration_amplitude";
  e.dofs = {"x", "y"};
  e.value = 4.5;
  e.threshold = 4.0;
  EXPECT_EQ(to_json_line(e),
            "{\"time\": 1.25, \"cycle\": 1250, \"kind\": \"detection\", \"detector\": "
            "\"acceleration_amplitude\", \"dofs\": [\"x\", \"y\"], \"value\": 4.5, "
            "\"threshold\": 4, \"reason\": \"\"}");
  e.value = std::numeric_limits<double>::infinity();
  EXPECT_NE(to_json_line(e).find("\"value\": null"), std::string::npos);
}

}  // namespace
}  // namespace steady::sim
