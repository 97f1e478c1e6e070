#include "spatial_change_detection/master_reconnect.h"

#include <cstdint>
#include <vector>

#include <ros/master.h>
#include <ros/network.h>
#include <ros/xmlrpc_manager.h>
#include <xmlrpcpp/XmlRpcClient.h>

namespace spatial_change_detection
{
namespace
{
constexpr int kServiceRefreshChecks = 5;  // services are looked up every this many checks

using XmlRpc::XmlRpcValue;

XmlRpcValue args(std::initializer_list<std::string> values)
{
  XmlRpcValue a;
  int i = 0;
  for (const std::string& v : values)
    a[i++] = v;
  return a;
}

bool masterCall(const std::string& method, const XmlRpcValue& request, XmlRpcValue* payload)
{
  XmlRpcValue response, p;
  const bool ok = ros::master::execute(method, request, response, p, false);
  if (payload)
    *payload = p;
  return ok;
}

/** A slave-API call on this node's own XML-RPC server (getPublications, publisherUpdate, ...):
 *  the public way to reach roscpp's topic bookkeeping. It serves on its own thread. */
bool selfCall(const std::string& method, const XmlRpcValue& request, XmlRpcValue* payload)
{
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(ros::XMLRPCManager::instance()->getServerURI(), host, port))
    return false;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpcValue response;
  const bool ok = client.execute(method.c_str(), request, response) && response.getType() == XmlRpcValue::TypeArray &&
                  response.size() == 3 && static_cast<int>(response[0]) == 1;
  client.close();
  if (ok && payload)
    *payload = response[2];
  return ok;
}
}  // namespace

MasterReconnect::MasterReconnect(ros::NodeHandle nh, double period_s)
{
  timer_ = nh.createWallTimer(ros::WallDuration(period_s), &MasterReconnect::check, this);
}

void MasterReconnect::check(const ros::WallTimerEvent&)
{
  const std::string me = ros::this_node::getName();
  if (!ros::master::check())
    return;  // down: wait for it
  if (masterCall("lookupNode", args({ me, me }), nullptr))
  {
    if (checks_++ % kServiceRefreshChecks == 0)
      rememberServices();
    return;
  }
  ROS_WARN("%s: the master does not know this node (roscore restarted?): registering again", me.c_str());
  if (registerAgain())
  {
    ++reconnections_;
    ROS_WARN("%s: registered again with the new master (%d time(s)); parameters set since its start are lost",
             me.c_str(), reconnections_);
  }
}

void MasterReconnect::rememberServices()
{
  const std::string me = ros::this_node::getName();
  XmlRpcValue state;
  if (!masterCall("getSystemState", args({ me }), &state) || state.size() < 3)
    return;
  XmlRpcValue& services = state[2];
  for (int i = 0; i < services.size(); ++i)
  {
    const std::string name = services[i][0];
    for (int j = 0; j < services[i][1].size(); ++j)
    {
      XmlRpcValue uri;
      if (static_cast<std::string>(services[i][1][j]) == me && !services_.count(name) &&
          masterCall("lookupService", args({ me, name }), &uri))
        services_[name] = static_cast<std::string>(uri);
    }
  }
}

bool MasterReconnect::registerAgain()
{
  const std::string me = ros::this_node::getName(), api = ros::XMLRPCManager::instance()->getServerURI();
  XmlRpcValue pubs, subs;
  if (!selfCall("getPublications", args({ me }), &pubs) || !selfCall("getSubscriptions", args({ me }), &subs))
    return false;
  bool ok = true;
  for (int i = 0; i < pubs.size(); ++i)
    ok = masterCall("registerPublisher", args({ me, pubs[i][0], pubs[i][1], api }), nullptr) && ok;
  for (const auto& s : services_)
    ok = masterCall("registerService", args({ me, s.first, s.second, api }), nullptr) && ok;
  for (int i = 0; i < subs.size(); ++i)
  {
    XmlRpcValue publishers;
    if (!masterCall("registerSubscriber", args({ me, subs[i][0], subs[i][1], api }), &publishers))
    {
      ok = false;
      continue;
    }
    // As the master would tell us: the current publishers of the topic, to connect to.
    XmlRpcValue update;
    update[0] = std::string("/master");
    update[1] = subs[i][0];
    update[2] = publishers;
    selfCall("publisherUpdate", update, nullptr);
  }
  return ok;
}

}  // namespace spatial_change_detection
